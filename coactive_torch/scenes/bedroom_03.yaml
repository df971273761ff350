# A child's small bedroom: the kid reads a book at the desk, toys are scattered on the bed and shelf.
id: bedroom_03
room_type: bedroom
description: Small kids' room with a single bed on the north wall, a desk on the south wall and a low toy shelf on the east wall.
bounds: {x: [0.0, 4.5], y: [0.0, 4.0]}
objects:
  - {id: bed_1, category: bed, attributes: {colour: pink, size: small, material: fabric},
     pose: [0.95, 3.5, 0], extents: [1.9, 0.95, 0.5]}
  - {id: nightstand_1, category: nightstand, attributes: {colour: white, material: wood, size: small},
     pose: [0.225, 2.45, 0], extents: [0.45, 0.45, 0.5]}
  - {id: lamp_1, category: lamp, attributes: {colour: yellow, size: small, material: plastic}, on: nightstand_1,
     pose: [0.095, 2.32], extents: [0.18, 0.18, 0.35], state: {on: true}}
  - {id: desk_1, category: desk, attributes: {colour: white, material: wood, size: small},
     pose: [3.3, 0.3, 90], extents: [0.6, 1.2, 0.72]}
  - {id: chair_1, category: chair, attributes: {colour: green, material: plastic, size: small},
     pose: [3.0, 0.95, -90], extents: [0.45, 0.45, 0.85]}
  - {id: bookshelf_1, category: bookshelf, attributes: {colour: blue, material: wood, size: small},
     pose: [4.3, 2.0, 180], extents: [0.4, 1.0, 1.0]}
  - {id: wardrobe_1, category: wardrobe, attributes: {colour: white, material: wood, size: medium},
     pose: [3.6, 3.7, -90], extents: [0.6, 1.2, 2.0], state: {open: false}}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [1.0, 3.98, -90],
     extents: [0.1, 1.0, 1.0], elevation: 1.0}
  - {id: door_1, category: door, attributes: {colour: white, material: wood}, pose: [1.0, 0.02, 90],
     extents: [0.1, 0.9, 2.05]}
  - {id: trash_can_1, category: trash_can, attributes: {colour: pink, material: plastic, size: small},
     pose: [2.45, 0.2, 0], extents: [0.3, 0.3, 0.35]}
  - {id: book_1, category: book, attributes: {colour: purple, material: paper, size: small},
     on: nightstand_1, pose: [0.33, 2.55, 90], extents: [0.22, 0.16, 0.03]}
  - {id: book_2, category: book, attributes: {colour: blue, material: paper},
     on: bookshelf_1, pose: [4.25, 1.75], extents: [0.16, 0.22, 0.04]}
  - {id: book_3, category: book, attributes: {colour: green, material: paper},
     on: desk_1, pose: [3.0, 0.4], extents: [0.22, 0.16, 0.04]}
  - {id: toy_1, category: toy, attributes: {colour: red, material: plastic, size: small},
     on: bookshelf_1, pose: [4.25, 2.25], extents: [0.15, 0.1, 0.1]}
  - {id: toy_2, category: toy, attributes: {colour: blue, material: fabric, size: medium},
     on: bed_1, pose: [1.6, 3.2], extents: [0.25, 0.2, 0.15]}
  - {id: laptop_1, category: laptop, attributes: {colour: white, material: plastic},
     on: desk_1, pose: [3.6, 0.3], extents: [0.33, 0.23, 0.02], state: {on: false}}
  - {id: mug_1, category: mug, attributes: {colour: orange, material: plastic, size: small},
     on: desk_1, pose: [3.3, 0.45], extents: [0.09, 0.09, 0.1]}
  - {id: blanket_1, category: blanket, attributes: {colour: yellow, material: fabric},
     in: wardrobe_1, pose: [3.6, 3.62], extents: [0.4, 0.3, 0.15], elevation: 0.9}
people:
  - {id: person_1, pose: [3.0, 0.95, -90], activity: reading, posture: sitting, attends_to: book_3}
robot:
  pose: [2.3, 2.0, 0]
