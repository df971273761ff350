# A bedroom with a home office corner: someone works at the desk while the wardrobe stands open.
id: bedroom_02
room_type: bedroom
description: Bed with its head on the west wall, desk under the east window, open wardrobe on the south wall.
bounds: {x: [0.0, 6.0], y: [0.0, 5.0]}
objects:
  - {id: bed_1, category: bed, attributes: {colour: blue, size: large, material: fabric},
     pose: [1.0, 3.2, 0], extents: [2.0, 1.4, 0.55]}
  - {id: nightstand_1, category: nightstand, attributes: {colour: white, material: wood, size: small},
     pose: [0.225, 4.4, 0], extents: [0.45, 0.45, 0.55]}
  - {id: nightstand_2, category: nightstand, attributes: {colour: white, material: wood, size: small},
     pose: [0.225, 1.95, 0], extents: [0.45, 0.45, 0.55]}
  - {id: lamp_1, category: lamp, attributes: {colour: yellow, size: small}, on: nightstand_1,
     pose: [0.15, 4.5], extents: [0.2, 0.2, 0.4], state: {on: true}}
  - {id: lamp_2, category: lamp, attributes: {colour: white, size: small}, on: nightstand_2,
     pose: [0.15, 1.85], extents: [0.2, 0.2, 0.4], state: {on: false}}
  - {id: desk_1, category: desk, attributes: {colour: black, material: metal},
     pose: [5.65, 3.8, 180], extents: [0.7, 1.4, 0.75]}
  - {id: chair_1, category: chair, attributes: {colour: red, material: plastic},
     pose: [4.85, 4.1, 0], extents: [0.5, 0.5, 0.9]}
  - {id: wardrobe_1, category: wardrobe, attributes: {colour: brown, material: wood, size: large},
     pose: [4.2, 0.3, 90], extents: [0.6, 1.8, 2.1], state: {open: true}}
  - {id: dresser_1, category: dresser, attributes: {colour: white, material: wood, size: medium},
     pose: [3.4, 4.75, -90], extents: [0.5, 1.2, 0.85]}
  - {id: armchair_1, category: armchair, attributes: {colour: grey, material: fabric},
     pose: [1.0, 0.5, 90], extents: [0.8, 0.8, 0.9]}
  - {id: trash_can_1, category: trash_can, attributes: {colour: white, material: plastic, size: small},
     pose: [5.75, 2.6, 0], extents: [0.3, 0.3, 0.4]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [5.98, 3.8, 180],
     extents: [0.1, 1.2, 1.2], elevation: 1.0}
  - {id: window_2, category: window, attributes: {colour: white}, pose: [1.6, 4.98, -90],
     extents: [0.1, 1.0, 1.2], elevation: 1.0}
  - {id: door_1, category: door, attributes: {colour: white, material: wood}, pose: [2.5, 0.02, 90],
     extents: [0.1, 0.9, 2.05]}
  - {id: laptop_1, category: laptop, attributes: {colour: grey, material: metal},
     on: desk_1, pose: [5.5, 4.1], extents: [0.23, 0.33, 0.02], state: {on: true}}
  - {id: mug_1, category: mug, attributes: {colour: white, material: ceramic, size: small},
     on: desk_1, pose: [5.45, 3.4], extents: [0.09, 0.09, 0.11]}
  - {id: book_1, category: book, attributes: {colour: black, material: paper},
     on: desk_1, pose: [5.5, 3.65], extents: [0.16, 0.22, 0.04]}
  - {id: pillow_1, category: pillow, attributes: {colour: white, material: fabric},
     on: bed_1, pose: [0.6, 2.75], extents: [0.3, 0.45, 0.12]}
  - {id: pillow_2, category: pillow, attributes: {colour: blue, material: fabric},
     on: bed_1, pose: [0.6, 3.65], extents: [0.3, 0.45, 0.12]}
  - {id: phone_1, category: phone, attributes: {colour: silver, material: glass},
     on: nightstand_1, pose: [0.35, 4.27], extents: [0.07, 0.15, 0.01]}
  - {id: towel_1, category: towel, attributes: {colour: white, material: fabric},
     in: wardrobe_1, pose: [3.8, 0.4], extents: [0.3, 0.2, 0.05], elevation: 0.9}
  - {id: towel_2, category: towel, attributes: {colour: blue, material: fabric},
     in: wardrobe_1, pose: [4.6, 0.4], extents: [0.3, 0.2, 0.05], elevation: 0.9}
  - {id: vase_1, category: vase, attributes: {colour: pink, material: ceramic, size: small},
     on: dresser_1, pose: [3.1, 4.7], extents: [0.12, 0.12, 0.22]}
  - {id: clock_1, category: clock, attributes: {colour: black, material: plastic, size: small},
     on: dresser_1, pose: [3.7, 4.7], extents: [0.15, 0.06, 0.15]}
people:
  - {id: person_1, pose: [4.85, 4.1, 0], activity: working, posture: sitting, attends_to: laptop_1}
robot:
  pose: [2.8, 1.8, 90]
