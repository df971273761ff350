# A large open-plan living and dining room: TV on the west side, dinner being eaten on the east side.
id: living_room_04
room_type: living_room
description: Big living-dining room split by a short partition; sofa and TV in the west, dining table and sideboard in the east.
bounds: {x: [0.0, 8.0], y: [0.0, 7.0]}
walls:
  - {from: [4.8, 7.0], to: [4.8, 4.4]}
objects:
  - {id: tv_stand_1, category: tv_stand, attributes: {colour: brown, material: wood, size: large},
     pose: [0.225, 5.0, 0], extents: [0.45, 1.8, 0.55]}
  - {id: tv_1, category: tv, attributes: {colour: black, size: large}, on: tv_stand_1,
     pose: [0.2, 5.0, 0], extents: [0.12, 1.4, 0.8], state: {on: true}}
  - {id: sofa_1, category: sofa, attributes: {colour: blue, size: large, material: fabric},
     pose: [3.3, 5.0, 180], extents: [1.0, 2.2, 0.85]}
  - {id: coffee_table_1, category: coffee_table, attributes: {colour: black, material: wood},
     pose: [1.8, 5.0, 0], extents: [0.6, 1.2, 0.42]}
  - {id: lamp_1, category: lamp, attributes: {colour: white, size: large}, pose: [0.35, 6.65, 0],
     extents: [0.35, 0.35, 1.6], state: {on: true}}
  - {id: lamp_2, category: lamp, attributes: {colour: grey, size: large}, pose: [0.35, 3.35, 0],
     extents: [0.35, 0.35, 1.6], state: {on: false}}
  - {id: bookshelf_1, category: bookshelf, attributes: {colour: white, material: wood, size: medium},
     pose: [1.5, 0.2, 90], extents: [0.4, 1.6, 1.1]}
  - {id: armchair_1, category: armchair, attributes: {colour: brown, material: leather},
     pose: [3.4, 0.6, 90], extents: [0.85, 0.85, 0.95]}
  - {id: side_table_1, category: side_table, attributes: {colour: brown, material: wood, size: small},
     pose: [4.3, 0.4, 0], extents: [0.5, 0.5, 0.55]}
  - {id: dining_table_1, category: dining_table, attributes: {colour: brown, material: wood, size: large},
     pose: [6.4, 5.5, 0], extents: [1.4, 0.9, 0.76]}
  - {id: chair_1, category: chair, attributes: {colour: brown, material: wood},
     pose: [6.1, 6.4, -90], extents: [0.45, 0.45, 0.9]}
  - {id: chair_2, category: chair, attributes: {colour: brown, material: wood},
     pose: [6.75, 6.4, -90], extents: [0.45, 0.45, 0.9]}
  - {id: chair_3, category: chair, attributes: {colour: white, material: wood},
     pose: [7.55, 5.5, 180], extents: [0.45, 0.45, 0.9]}
  - {id: cabinet_1, category: cabinet, attributes: {colour: white, material: wood, size: large},
     pose: [7.75, 3.6, 180], extents: [0.5, 1.4, 0.85], state: {open: false}}
  - {id: plant_1, category: plant, attributes: {colour: green, size: large},
     pose: [5.2, 0.35, 0], extents: [0.5, 0.5, 1.2]}
  - {id: plant_2, category: plant, attributes: {colour: green, size: small},
     pose: [7.6, 0.4, 0], extents: [0.4, 0.4, 0.7]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [6.4, 6.98, -90],
     extents: [0.1, 1.6, 1.2], elevation: 0.9}
  - {id: window_2, category: window, attributes: {colour: white}, pose: [6.4, 0.02, 90],
     extents: [0.1, 1.6, 1.2], elevation: 0.9}
  - {id: door_1, category: door, attributes: {colour: white, material: wood}, pose: [0.02, 1.6, 0],
     extents: [0.1, 0.9, 2.05]}
  - {id: remote_1, category: remote, attributes: {colour: black, material: plastic},
     on: coffee_table_1, pose: [1.65, 4.6], extents: [0.18, 0.05, 0.03]}
  - {id: mug_1, category: mug, attributes: {colour: yellow, material: ceramic, size: small},
     on: coffee_table_1, pose: [1.75, 5.4], extents: [0.09, 0.09, 0.11]}
  - {id: plate_1, category: plate, attributes: {colour: white, material: ceramic},
     on: dining_table_1, pose: [6.85, 5.35], extents: [0.26, 0.26, 0.02]}
  - {id: glass_1, category: glass, attributes: {material: glass, size: small},
     on: dining_table_1, pose: [6.55, 5.2], extents: [0.08, 0.08, 0.12]}
  - {id: cup_1, category: cup, attributes: {colour: white, material: ceramic, size: small},
     on: dining_table_1, pose: [6.35, 5.2], extents: [0.08, 0.08, 0.09]}
  - {id: bowl_1, category: bowl, attributes: {colour: red, material: ceramic, size: medium},
     on: dining_table_1, pose: [5.9, 5.3], extents: [0.18, 0.18, 0.08]}
  - {id: bowl_2, category: bowl, attributes: {colour: white, material: ceramic, size: medium},
     on: dining_table_1, pose: [5.95, 5.75], extents: [0.18, 0.18, 0.08]}
  - {id: vase_1, category: vase, attributes: {colour: blue, material: glass, size: medium},
     on: cabinet_1, pose: [7.65, 3.2], extents: [0.14, 0.14, 0.3]}
  - {id: bottle_1, category: bottle, attributes: {colour: green, material: glass},
     on: cabinet_1, pose: [7.65, 3.95], extents: [0.08, 0.08, 0.3]}
  - {id: book_1, category: book, attributes: {colour: red, material: paper},
     on: bookshelf_1, pose: [1.1, 0.25], extents: [0.22, 0.16, 0.04]}
  - {id: book_2, category: book, attributes: {colour: blue, material: paper},
     on: bookshelf_1, pose: [1.5, 0.25], extents: [0.22, 0.16, 0.04]}
  - {id: clock_1, category: clock, attributes: {colour: silver, material: metal, size: small},
     on: bookshelf_1, pose: [1.95, 0.25], extents: [0.15, 0.06, 0.15]}
  - {id: magazine_1, category: magazine, attributes: {colour: orange, material: paper},
     on: side_table_1, pose: [4.3, 0.45], extents: [0.28, 0.21, 0.01]}
people:
  - {id: person_1, pose: [3.3, 5.3, 180], activity: watching_tv, posture: sitting, attends_to: tv_1}
  - {id: person_2, pose: [7.55, 5.5, 180], activity: eating, posture: sitting, attends_to: dining_table_1}
robot:
  pose: [4.0, 2.5, 0]
