# A master bedroom on a lazy morning: one person watches TV from the bed, another rests by the window.
id: bedroom_04
room_type: bedroom
description: Large bedroom with the bed facing a TV on the east dresser, an open wardrobe on the north wall and an armchair by the south window.
bounds: {x: [0.0, 7.0], y: [0.0, 5.5]}
objects:
  - {id: bed_1, category: bed, attributes: {colour: grey, size: large, material: fabric},
     pose: [1.05, 2.75, 0], extents: [2.1, 1.8, 0.6]}
  - {id: nightstand_1, category: nightstand, attributes: {colour: black, material: wood, size: small},
     pose: [0.225, 4.15, 0], extents: [0.45, 0.5, 0.55]}
  - {id: nightstand_2, category: nightstand, attributes: {colour: black, material: wood, size: small},
     pose: [0.225, 1.35, 0], extents: [0.45, 0.5, 0.55]}
  - {id: lamp_1, category: lamp, attributes: {colour: white, size: small}, on: nightstand_1,
     pose: [0.13, 4.25], extents: [0.2, 0.2, 0.45], state: {on: true}}
  - {id: lamp_2, category: lamp, attributes: {colour: black, size: small}, on: nightstand_2,
     pose: [0.13, 1.25], extents: [0.2, 0.2, 0.45], state: {on: false}}
  - {id: dresser_1, category: dresser, attributes: {colour: brown, material: wood, size: large},
     pose: [6.75, 2.75, 180], extents: [0.5, 1.6, 0.8]}
  - {id: tv_1, category: tv, attributes: {colour: black, size: medium}, on: dresser_1,
     pose: [6.8, 2.75, 180], extents: [0.1, 1.1, 0.65], state: {on: true}}
  - {id: wardrobe_1, category: wardrobe, attributes: {colour: white, material: wood, size: large},
     pose: [4.0, 5.2, -90], extents: [0.6, 2.0, 2.1], state: {open: true}}
  - {id: armchair_1, category: armchair, attributes: {colour: beige, material: fabric},
     pose: [5.2, 0.5, 90], extents: [0.85, 0.85, 0.95]}
  - {id: side_table_1, category: side_table, attributes: {colour: white, material: metal, size: small},
     pose: [6.2, 0.35, 0], extents: [0.5, 0.5, 0.55]}
  - {id: plant_1, category: plant, attributes: {colour: green, size: large},
     pose: [6.7, 5.2, 0], extents: [0.45, 0.45, 1.2]}
  - {id: trash_can_1, category: trash_can, attributes: {colour: white, material: plastic, size: small},
     pose: [2.6, 0.25, 0], extents: [0.3, 0.3, 0.4]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [5.2, 0.02, 90],
     extents: [0.1, 1.6, 1.3], elevation: 0.8}
  - {id: window_2, category: window, attributes: {colour: white}, pose: [1.2, 5.48, -90],
     extents: [0.1, 1.2, 1.3], elevation: 0.8}
  - {id: door_1, category: door, attributes: {colour: brown, material: wood}, pose: [6.98, 4.3, 180],
     extents: [0.1, 0.9, 2.05]}
  - {id: mug_1, category: mug, attributes: {colour: red, material: ceramic, size: small},
     on: nightstand_1, pose: [0.35, 4.03], extents: [0.09, 0.09, 0.11]}
  - {id: mug_2, category: mug, attributes: {colour: white, material: ceramic, size: small},
     on: nightstand_2, pose: [0.35, 1.47], extents: [0.09, 0.09, 0.11]}
  - {id: remote_1, category: remote, attributes: {colour: black, material: plastic},
     on: dresser_1, pose: [6.6, 2.05, 90], extents: [0.18, 0.05, 0.03]}
  - {id: keys_1, category: keys, attributes: {colour: silver, material: metal},
     on: dresser_1, pose: [6.6, 3.45], extents: [0.08, 0.05, 0.02]}
  - {id: book_1, category: book, attributes: {colour: brown, material: paper},
     on: side_table_1, pose: [6.27, 0.3], extents: [0.22, 0.16, 0.04]}
  - {id: glass_1, category: glass, attributes: {material: glass, size: small},
     on: side_table_1, pose: [6.05, 0.45], extents: [0.08, 0.08, 0.12]}
  - {id: towel_1, category: towel, attributes: {colour: green, material: fabric},
     in: wardrobe_1, pose: [3.5, 5.2], extents: [0.2, 0.3, 0.05], elevation: 0.9}
  - {id: blanket_1, category: blanket, attributes: {colour: red, material: fabric},
     in: wardrobe_1, pose: [4.4, 5.2], extents: [0.3, 0.4, 0.15], elevation: 1.0}
  - {id: pillow_1, category: pillow, attributes: {colour: white, material: fabric},
     on: bed_1, pose: [0.55, 3.4], extents: [0.3, 0.5, 0.12]}
people:
  - {id: person_1, pose: [1.2, 3.2, 0], activity: watching_tv, posture: lying, attends_to: tv_1}
  - {id: person_2, pose: [5.2, 0.5, 90], activity: resting, posture: sitting}
robot:
  pose: [3.8, 2.5, 0]
