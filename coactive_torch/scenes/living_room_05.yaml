# An evening chat: two people talk across the coffee table, the TV is off and the kids' toys lie around.
id: living_room_05
room_type: living_room
description: Grey sofa on the south wall between two side tables with table lamps, an armchair to the east and a TV on the north wall.
bounds: {x: [0.0, 6.5], y: [0.0, 5.0]}
objects:
  - {id: sofa_1, category: sofa, attributes: {colour: grey, size: large, material: fabric},
     pose: [3.0, 0.475, 90], extents: [0.95, 2.2, 0.85]}
  - {id: side_table_1, category: side_table, attributes: {colour: white, material: wood, size: small},
     pose: [1.45, 0.3, 0], extents: [0.55, 0.55, 0.6]}
  - {id: side_table_2, category: side_table, attributes: {colour: white, material: wood, size: small},
     pose: [4.55, 0.3, 0], extents: [0.55, 0.55, 0.6]}
  - {id: lamp_1, category: lamp, attributes: {colour: white, size: small}, on: side_table_1,
     pose: [1.35, 0.2, 0], extents: [0.25, 0.25, 0.5], state: {on: true}}
  - {id: lamp_2, category: lamp, attributes: {colour: black, size: small}, on: side_table_2,
     pose: [4.65, 0.2, 0], extents: [0.25, 0.25, 0.5], state: {on: false}}
  - {id: armchair_1, category: armchair, attributes: {colour: orange, material: fabric},
     pose: [5.6, 2.2, 180], extents: [0.9, 0.9, 0.95]}
  - {id: coffee_table_1, category: coffee_table, attributes: {colour: brown, material: wood},
     pose: [3.0, 2.0, 0], extents: [1.1, 0.6, 0.42]}
  - {id: tv_stand_1, category: tv_stand, attributes: {colour: grey, material: wood},
     pose: [3.0, 4.775, -90], extents: [0.45, 1.6, 0.5]}
  - {id: tv_1, category: tv, attributes: {colour: black, size: large}, on: tv_stand_1,
     pose: [3.0, 4.83, -90], extents: [0.1, 1.2, 0.7], state: {on: false}}
  - {id: bookshelf_1, category: bookshelf, attributes: {colour: black, material: metal, size: large},
     pose: [0.2, 3.2, 0], extents: [0.4, 1.2, 1.9]}
  - {id: plant_1, category: plant, attributes: {colour: green, size: medium},
     pose: [6.2, 4.7, 0], extents: [0.4, 0.4, 1.0]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [6.48, 3.5, 180],
     extents: [0.1, 1.2, 1.2], elevation: 0.9}
  - {id: laptop_1, category: laptop, attributes: {colour: black, material: plastic},
     on: coffee_table_1, pose: [2.75, 2.05], extents: [0.33, 0.23, 0.02], state: {on: false}}
  - {id: mug_1, category: mug, attributes: {colour: green, material: ceramic, size: small},
     on: coffee_table_1, pose: [3.15, 2.1], extents: [0.09, 0.09, 0.11]}
  - {id: cup_1, category: cup, attributes: {colour: white, material: ceramic, size: small},
     on: coffee_table_1, pose: [3.35, 2.1], extents: [0.08, 0.08, 0.09]}
  - {id: remote_1, category: remote, attributes: {colour: black, material: plastic},
     on: coffee_table_1, pose: [3.2, 1.85], extents: [0.18, 0.05, 0.03]}
  - {id: toy_1, category: toy, attributes: {colour: red, material: plastic, size: small},
     on: sofa_1, pose: [2.2, 0.7], extents: [0.15, 0.1, 0.1]}
  - {id: toy_2, category: toy, attributes: {colour: blue, material: plastic, size: small},
     on: sofa_1, pose: [3.8, 0.7], extents: [0.15, 0.1, 0.1]}
  - {id: blanket_1, category: blanket, attributes: {colour: purple, material: fabric},
     on: sofa_1, pose: [3.0, 0.65], extents: [0.4, 0.3, 0.08]}
  - {id: book_1, category: book, attributes: {colour: yellow, material: paper},
     on: side_table_1, pose: [1.45, 0.47], extents: [0.22, 0.16, 0.04]}
  - {id: glass_1, category: glass, attributes: {material: glass, size: small},
     on: side_table_2, pose: [4.4, 0.47], extents: [0.08, 0.08, 0.12]}
people:
  - {id: person_1, pose: [2.5, 0.5, 30], activity: talking, posture: sitting}
  - {id: person_2, pose: [5.6, 2.2, 180], activity: talking, posture: sitting}
robot:
  pose: [1.2, 4.0, -45]
