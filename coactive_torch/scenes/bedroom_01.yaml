# Night time: someone sleeps in the double bed; one bedside lamp is still on.
id: bedroom_01
room_type: bedroom
description: Double bed against the north wall between two nightstands, wardrobe on the east wall, dresser on the west wall.
bounds: {x: [0.0, 5.0], y: [0.0, 4.5]}
objects:
  - {id: bed_1, category: bed, attributes: {colour: white, size: large, material: fabric},
     pose: [2.5, 3.5, -90], extents: [2.0, 1.6, 0.55]}
  - {id: nightstand_1, category: nightstand, attributes: {colour: brown, material: wood, size: small},
     pose: [1.3, 4.25, -90], extents: [0.4, 0.45, 0.55]}
  - {id: nightstand_2, category: nightstand, attributes: {colour: brown, material: wood, size: small},
     pose: [3.7, 4.25, -90], extents: [0.4, 0.45, 0.55]}
  - {id: lamp_1, category: lamp, attributes: {colour: white, size: small}, on: nightstand_1,
     pose: [1.3, 4.35], extents: [0.2, 0.2, 0.4], state: {on: false}}
  - {id: lamp_2, category: lamp, attributes: {colour: white, size: small}, on: nightstand_2,
     pose: [3.7, 4.35], extents: [0.2, 0.2, 0.4], state: {on: true}}
  - {id: wardrobe_1, category: wardrobe, attributes: {colour: white, material: wood, size: large},
     pose: [4.7, 1.2, 180], extents: [0.6, 1.6, 2.0], state: {open: false}}
  - {id: dresser_1, category: dresser, attributes: {colour: brown, material: wood, size: medium},
     pose: [0.25, 1.3, 0], extents: [0.5, 1.2, 0.9]}
  - {id: trash_can_1, category: trash_can, attributes: {colour: black, material: metal, size: small},
     pose: [3.2, 0.3, 0], extents: [0.3, 0.3, 0.4]}
  - {id: plant_1, category: plant, attributes: {colour: green, size: medium},
     pose: [4.7, 4.2, 0], extents: [0.4, 0.4, 1.0]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [2.0, 0.02, 90],
     extents: [0.1, 1.4, 1.3], elevation: 0.8}
  - {id: door_1, category: door, attributes: {colour: white, material: wood}, pose: [0.02, 3.0, 0],
     extents: [0.1, 0.9, 2.05]}
  - {id: phone_1, category: phone, attributes: {colour: black, material: plastic},
     on: nightstand_1, pose: [1.3, 4.15], extents: [0.15, 0.07, 0.01]}
  - {id: glass_1, category: glass, attributes: {material: glass, size: small},
     on: nightstand_2, pose: [3.6, 4.15], extents: [0.08, 0.08, 0.12]}
  - {id: blanket_1, category: blanket, attributes: {colour: grey, material: fabric},
     in: wardrobe_1, pose: [4.65, 1.0], extents: [0.4, 0.3, 0.15], elevation: 1.0}
  - {id: towel_1, category: towel, attributes: {colour: white, material: fabric},
     in: wardrobe_1, pose: [4.6, 1.6], extents: [0.3, 0.2, 0.05], elevation: 0.9}
  - {id: keys_1, category: keys, attributes: {colour: silver, material: metal},
     on: dresser_1, pose: [0.35, 0.9], extents: [0.08, 0.05, 0.02]}
  - {id: box_1, category: box, attributes: {colour: red, material: paper, size: small},
     on: dresser_1, pose: [0.3, 1.35], extents: [0.2, 0.15, 0.1]}
  - {id: box_2, category: box, attributes: {colour: blue, material: paper, size: small},
     on: dresser_1, pose: [0.3, 1.7], extents: [0.2, 0.15, 0.1]}
people:
  - {id: person_1, pose: [2.1, 3.4, -90], activity: sleeping, posture: lying, attends_to: bed_1}
robot:
  pose: [2.5, 1.3, 90]
