# A family living room: one person watches TV from the sofa, another reads in the window nook.
id: living_room_02
room_type: living_room
description: Beige sofa facing a north-wall TV, two armchairs, a low bookshelf and a reading nook by the east window.
bounds: {x: [0.0, 7.0], y: [0.0, 5.5]}
objects:
  - {id: tv_stand_1, category: tv_stand, attributes: {colour: black, material: wood, size: large},
     pose: [3.0, 5.275, -90], extents: [0.45, 1.8, 0.5]}
  - {id: tv_1, category: tv, attributes: {colour: black, size: large}, on: tv_stand_1,
     pose: [3.0, 5.33, -90], extents: [0.12, 1.3, 0.75], state: {on: true}}
  - {id: sofa_1, category: sofa, attributes: {colour: beige, size: large, material: fabric},
     pose: [3.0, 1.55, 90], extents: [0.95, 2.4, 0.85]}
  - {id: coffee_table_1, category: coffee_table, attributes: {colour: white, material: glass},
     pose: [3.0, 3.2, 0], extents: [1.2, 0.6, 0.42]}
  - {id: armchair_1, category: armchair, attributes: {colour: grey, material: fabric},
     pose: [0.9, 3.0, 0], extents: [0.85, 0.85, 0.9]}
  - {id: armchair_2, category: armchair, attributes: {colour: green, material: fabric},
     pose: [6.5, 0.9, 180], extents: [0.85, 0.85, 0.9]}
  - {id: side_table_1, category: side_table, attributes: {colour: brown, material: wood, size: small},
     pose: [5.5, 0.5, 0], extents: [0.6, 0.6, 0.55]}
  - {id: lamp_1, category: lamp, attributes: {colour: white, size: large}, pose: [6.6, 1.78, 0],
     extents: [0.35, 0.35, 1.6], state: {on: true}}
  - {id: lamp_2, category: lamp, attributes: {colour: black, size: large}, pose: [0.4, 4.0, 0],
     extents: [0.35, 0.35, 1.6], state: {on: false}}
  - {id: bookshelf_1, category: bookshelf, attributes: {colour: white, material: wood, size: medium},
     pose: [5.8, 5.325, -90], extents: [0.35, 1.6, 1.0]}
  - {id: plant_1, category: plant, attributes: {colour: green, size: medium},
     pose: [0.4, 5.1, 0], extents: [0.45, 0.45, 1.1]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [6.98, 3.2, 180],
     extents: [0.1, 1.5, 1.2], elevation: 0.9}
  - {id: door_1, category: door, attributes: {colour: brown, material: wood}, pose: [0.02, 1.2, 0],
     extents: [0.1, 0.9, 2.05]}
  - {id: mug_1, category: mug, attributes: {colour: red, material: ceramic, size: small},
     on: coffee_table_1, pose: [2.7, 3.35], extents: [0.09, 0.09, 0.11]}
  - {id: mug_2, category: mug, attributes: {colour: blue, material: ceramic, size: small},
     on: coffee_table_1, pose: [3.3, 3.35], extents: [0.09, 0.09, 0.11]}
  - {id: remote_1, category: remote, attributes: {colour: black, material: plastic},
     on: coffee_table_1, pose: [3.45, 3.1], extents: [0.18, 0.05, 0.03]}
  - {id: magazine_1, category: magazine, attributes: {colour: yellow, material: paper},
     on: coffee_table_1, pose: [2.6, 3.08], extents: [0.28, 0.21, 0.01]}
  - {id: book_1, category: book, attributes: {colour: red, material: paper},
     on: side_table_1, pose: [5.5, 0.33], extents: [0.22, 0.16, 0.04]}
  - {id: glass_1, category: glass, attributes: {material: glass, size: small},
     on: side_table_1, pose: [5.35, 0.65], extents: [0.08, 0.08, 0.12]}
  - {id: cup_1, category: cup, attributes: {colour: white, material: ceramic, size: small},
     on: side_table_1, pose: [5.58, 0.65], extents: [0.08, 0.08, 0.09]}
  - {id: book_2, category: book, attributes: {colour: green, material: paper},
     on: bookshelf_1, pose: [5.4, 5.3], extents: [0.22, 0.16, 0.04]}
  - {id: book_3, category: book, attributes: {colour: blue, material: paper},
     on: bookshelf_1, pose: [5.8, 5.3], extents: [0.22, 0.16, 0.04]}
  - {id: vase_1, category: vase, attributes: {colour: purple, material: glass, size: small},
     on: bookshelf_1, pose: [6.25, 5.32], extents: [0.12, 0.12, 0.25]}
people:
  - {id: person_1, pose: [2.6, 1.6, 90], activity: watching_tv, posture: sitting, attends_to: tv_1}
  - {id: person_2, pose: [6.5, 0.9, 180], activity: reading, posture: sitting, attends_to: book_1}
robot:
  pose: [4.8, 3.8, 180]
