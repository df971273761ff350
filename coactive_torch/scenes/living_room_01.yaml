# A small living room: someone watches TV from the sofa.
id: living_room_01
room_type: living_room
description: Sofa facing a wall-side TV, coffee table between them, reading corner by the window.
bounds: {x: [0.0, 6.0], y: [0.0, 5.0]}
objects:
  - {id: sofa_1, category: sofa, attributes: {colour: grey, size: large, material: fabric},
     pose: [1.6, 2.5, 0], extents: [0.9, 2.2, 0.85]}
  - {id: coffee_table_1, category: coffee_table, attributes: {colour: brown, material: wood},
     pose: [3.0, 2.5, 0], extents: [0.6, 1.2, 0.45]}
  - {id: tv_stand_1, category: tv_stand, attributes: {colour: black, material: wood},
     pose: [5.7, 2.5, 180], extents: [0.45, 1.6, 0.5]}
  - {id: tv_1, category: tv, attributes: {colour: black, size: large}, on: tv_stand_1,
     pose: [5.75, 2.5, 180], extents: [0.12, 1.2, 0.7], state: {on: true}}
  - {id: armchair_1, category: armchair, attributes: {colour: red, material: leather},
     pose: [1.0, 0.7, 45], extents: [0.85, 0.85, 0.9]}
  - {id: lamp_1, category: lamp, attributes: {colour: white}, pose: [0.3, 4.3, 0],
     extents: [0.35, 0.35, 1.6], state: {on: false}}
  - {id: bookshelf_1, category: bookshelf, attributes: {colour: white, material: wood},
     pose: [3.2, 4.78, -90], extents: [0.4, 1.4, 1.9]}
  - {id: side_table_1, category: side_table, attributes: {colour: brown, material: wood, size: small},
     pose: [1.6, 4.1, 0], extents: [0.5, 0.5, 0.55]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [0.02, 2.5, 0],
     extents: [0.1, 1.4, 1.2], elevation: 0.9}
  - {id: mug_1, category: mug, attributes: {colour: blue, material: ceramic, size: small},
     on: coffee_table_1, pose: [3.0, 2.2], extents: [0.09, 0.09, 0.11]}
  - {id: cup_1, category: cup, attributes: {colour: white, material: ceramic, size: small},
     on: coffee_table_1, pose: [2.9, 2.85], extents: [0.08, 0.08, 0.09]}
  - {id: remote_1, category: remote, attributes: {colour: black, material: plastic},
     on: sofa_1, pose: [1.7, 1.75], extents: [0.18, 0.05, 0.03]}
  - {id: book_1, category: book, attributes: {colour: green, material: paper},
     on: side_table_1, pose: [1.6, 4.1], extents: [0.22, 0.16, 0.04]}
  - {id: plant_1, category: plant, attributes: {colour: green, size: medium},
     pose: [5.6, 4.6, 0], extents: [0.4, 0.4, 0.9]}
people:
  - {id: person_1, pose: [1.6, 2.5, 0], activity: watching_tv, posture: sitting, attends_to: tv_1}
robot:
  pose: [4.2, 0.7, 90]
