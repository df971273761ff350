# A small apartment living room: someone works at the desk in the corner, the TV is off.
id: living_room_03
room_type: living_room
description: Compact room with a green sofa on the west wall, TV on the east wall and a work desk by the south wall.
bounds: {x: [0.0, 5.0], y: [0.0, 4.5]}
objects:
  - {id: sofa_1, category: sofa, attributes: {colour: green, size: medium, material: fabric},
     pose: [0.475, 2.6, 0], extents: [0.95, 2.0, 0.85]}
  - {id: tv_stand_1, category: tv_stand, attributes: {colour: white, material: wood},
     pose: [4.775, 2.6, 180], extents: [0.45, 1.4, 0.5]}
  - {id: tv_1, category: tv, attributes: {colour: black, size: medium}, on: tv_stand_1,
     pose: [4.82, 2.6, 180], extents: [0.1, 1.0, 0.6], state: {on: false}}
  - {id: coffee_table_1, category: coffee_table, attributes: {colour: brown, material: wood, size: small},
     pose: [2.0, 2.6, 0], extents: [0.55, 1.0, 0.42]}
  - {id: desk_1, category: desk, attributes: {colour: white, material: wood},
     pose: [3.6, 0.35, 90], extents: [0.7, 1.4, 0.75]}
  - {id: chair_1, category: chair, attributes: {colour: black, material: plastic},
     pose: [3.3, 1.05, -90], extents: [0.5, 0.5, 0.9]}
  - {id: bookshelf_1, category: bookshelf, attributes: {colour: brown, material: wood, size: large},
     pose: [3.5, 4.3, -90], extents: [0.4, 1.2, 1.8]}
  - {id: lamp_1, category: lamp, attributes: {colour: silver, material: metal}, pose: [0.3, 4.1, 0],
     extents: [0.35, 0.35, 1.6], state: {on: true}}
  - {id: side_table_1, category: side_table, attributes: {colour: black, material: metal, size: small},
     pose: [0.35, 1.2, 0], extents: [0.45, 0.45, 0.5]}
  - {id: plant_1, category: plant, attributes: {colour: green, size: large},
     pose: [4.7, 4.2, 0], extents: [0.4, 0.4, 1.0]}
  - {id: trash_can_1, category: trash_can, attributes: {colour: grey, material: plastic, size: small},
     pose: [2.5, 0.25, 0], extents: [0.3, 0.3, 0.4]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [1.5, 4.48, -90],
     extents: [0.1, 1.2, 1.2], elevation: 0.9}
  - {id: laptop_1, category: laptop, attributes: {colour: silver, material: metal},
     on: desk_1, pose: [3.3, 0.4], extents: [0.33, 0.23, 0.02], state: {on: true}}
  - {id: mug_1, category: mug, attributes: {colour: blue, material: ceramic, size: small},
     on: desk_1, pose: [3.95, 0.55], extents: [0.09, 0.09, 0.11]}
  - {id: cup_1, category: cup, attributes: {colour: white, material: ceramic, size: small},
     on: desk_1, pose: [4.15, 0.55], extents: [0.08, 0.08, 0.09]}
  - {id: phone_1, category: phone, attributes: {colour: black, material: plastic},
     on: desk_1, pose: [3.75, 0.5], extents: [0.07, 0.15, 0.01]}
  - {id: pillow_1, category: pillow, attributes: {colour: red, material: fabric},
     on: sofa_1, pose: [0.6, 1.9], extents: [0.4, 0.4, 0.15]}
  - {id: pillow_2, category: pillow, attributes: {colour: yellow, material: fabric},
     on: sofa_1, pose: [0.6, 3.3], extents: [0.4, 0.4, 0.15]}
  - {id: remote_1, category: remote, attributes: {colour: grey, material: plastic},
     on: coffee_table_1, pose: [2.15, 2.3], extents: [0.18, 0.05, 0.03]}
  - {id: book_1, category: book, attributes: {colour: orange, material: paper},
     on: coffee_table_1, pose: [2.05, 2.85], extents: [0.22, 0.16, 0.04]}
  - {id: glass_1, category: glass, attributes: {material: glass, size: medium},
     on: side_table_1, pose: [0.4, 1.2], extents: [0.08, 0.08, 0.14]}
people:
  - {id: person_1, pose: [3.3, 1.05, -90], activity: working, posture: sitting, attends_to: laptop_1}
robot:
  pose: [2.0, 1.25, 90]
