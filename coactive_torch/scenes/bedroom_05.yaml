# A guest bedroom late in the evening: one guest is asleep, the other reads in the armchair under the floor lamp.
id: bedroom_05
room_type: bedroom
description: Bed against the north wall, wardrobe on the west wall, dresser by the south door and a reading armchair in the north-east corner.
bounds: {x: [0.0, 5.5], y: [0.0, 4.5]}
objects:
  - {id: bed_1, category: bed, attributes: {colour: green, size: large, material: fabric},
     pose: [2.2, 3.5, -90], extents: [2.0, 1.5, 0.55]}
  - {id: nightstand_1, category: nightstand, attributes: {colour: white, material: wood, size: small},
     pose: [0.95, 4.25, -90], extents: [0.4, 0.45, 0.55]}
  - {id: nightstand_2, category: nightstand, attributes: {colour: brown, material: wood, size: small},
     pose: [3.4, 4.25, -90], extents: [0.4, 0.45, 0.55]}
  - {id: lamp_1, category: lamp, attributes: {colour: white, size: small}, on: nightstand_1,
     pose: [0.95, 4.35], extents: [0.2, 0.2, 0.4], state: {on: false}}
  - {id: armchair_1, category: armchair, attributes: {colour: red, material: leather},
     pose: [4.95, 3.8, 180], extents: [0.8, 0.8, 0.95]}
  - {id: side_table_1, category: side_table, attributes: {colour: black, material: wood, size: small},
     pose: [4.0, 3.8, 0], extents: [0.45, 0.45, 0.55]}
  - {id: lamp_2, category: lamp, attributes: {colour: black, size: large, material: metal},
     pose: [5.2, 4.35, 0], extents: [0.28, 0.28, 1.6], state: {on: true}}
  - {id: wardrobe_1, category: wardrobe, attributes: {colour: brown, material: wood, size: large},
     pose: [0.3, 1.5, 0], extents: [0.6, 1.5, 2.0], state: {open: false}}
  - {id: dresser_1, category: dresser, attributes: {colour: white, material: wood, size: medium},
     pose: [1.6, 0.25, 90], extents: [0.5, 1.4, 0.85]}
  - {id: plant_1, category: plant, attributes: {colour: green, size: small},
     pose: [5.2, 0.3, 0], extents: [0.4, 0.4, 0.8]}
  - {id: trash_can_1, category: trash_can, attributes: {colour: grey, material: metal, size: small},
     pose: [3.3, 0.2, 0], extents: [0.3, 0.3, 0.4]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [5.48, 2.0, 180],
     extents: [0.1, 1.4, 1.3], elevation: 0.8}
  - {id: door_1, category: door, attributes: {colour: white, material: wood}, pose: [4.2, 0.02, 90],
     extents: [0.1, 0.9, 2.05]}
  - {id: phone_1, category: phone, attributes: {colour: white, material: plastic},
     on: nightstand_1, pose: [0.95, 4.14], extents: [0.15, 0.07, 0.01]}
  - {id: glass_1, category: glass, attributes: {material: glass, size: small},
     on: nightstand_2, pose: [3.5, 4.15], extents: [0.08, 0.08, 0.12]}
  - {id: cup_1, category: cup, attributes: {colour: blue, material: ceramic, size: small},
     on: nightstand_2, pose: [3.3, 4.15], extents: [0.08, 0.08, 0.09]}
  - {id: book_1, category: book, attributes: {colour: white, material: paper},
     on: side_table_1, pose: [4.0, 3.72], extents: [0.22, 0.16, 0.04]}
  - {id: towel_1, category: towel, attributes: {colour: green, material: fabric},
     in: wardrobe_1, pose: [0.35, 1.15], extents: [0.2, 0.3, 0.05], elevation: 1.0}
  - {id: towel_2, category: towel, attributes: {colour: yellow, material: fabric},
     in: wardrobe_1, pose: [0.35, 1.85], extents: [0.2, 0.3, 0.05], elevation: 1.0}
  - {id: box_1, category: box, attributes: {colour: brown, material: paper, size: medium},
     on: dresser_1, pose: [1.2, 0.3], extents: [0.3, 0.25, 0.15]}
  - {id: keys_1, category: keys, attributes: {colour: silver, material: metal},
     on: dresser_1, pose: [1.7, 0.35], extents: [0.08, 0.05, 0.02]}
  - {id: vase_1, category: vase, attributes: {colour: white, material: ceramic, size: small},
     on: dresser_1, pose: [2.05, 0.3], extents: [0.12, 0.12, 0.25]}
people:
  - {id: person_1, pose: [1.9, 3.4, -90], activity: sleeping, posture: lying, attends_to: bed_1}
  - {id: person_2, pose: [4.95, 3.8, 180], activity: reading, posture: sitting, attends_to: book_1}
robot:
  pose: [3.0, 1.6, 90]
