# A small square kitchen at lunch: someone eats at the little table; the fridge and the microwave stand open.
id: kitchen_04
room_type: kitchen
description: Single counter run on the west wall (fridge, counter with microwave, sink, stove, counter), cabinet and dishwasher on the south wall, a small table in the north-east.
bounds: {x: [0.0, 4.5], y: [0.0, 4.5]}
objects:
  - {id: fridge_1, category: fridge, attributes: {colour: white, material: metal, size: medium},
     pose: [0.35, 4.1, 0], extents: [0.7, 0.8, 1.8], state: {open: true}}
  - {id: counter_1, category: counter, attributes: {colour: beige, material: wood},
     pose: [0.3, 3.1, 0], extents: [0.6, 1.2, 0.9]}
  - {id: microwave_1, category: microwave, attributes: {colour: white, material: plastic}, on: counter_1,
     pose: [0.22, 3.35, 0], extents: [0.35, 0.5, 0.3], state: {open: true, on: false}}
  - {id: sink_1, category: sink, attributes: {colour: white, material: ceramic},
     pose: [0.3, 2.1, 0], extents: [0.6, 0.8, 0.9]}
  - {id: stove_1, category: stove, attributes: {colour: white, material: steel},
     pose: [0.3, 1.325, 0], extents: [0.6, 0.75, 0.9], state: {on: false}}
  - {id: counter_2, category: counter, attributes: {colour: beige, material: wood},
     pose: [0.3, 0.475, 0], extents: [0.6, 0.95, 0.9]}
  - {id: cabinet_1, category: cabinet, attributes: {colour: green, material: wood},
     pose: [2.4, 0.3, 90], extents: [0.6, 0.8, 0.9], state: {open: false}}
  - {id: dishwasher_1, category: dishwasher, attributes: {colour: white, material: metal},
     pose: [3.1, 0.3, 90], extents: [0.6, 0.6, 0.85], state: {open: false}}
  - {id: trash_can_1, category: trash_can, attributes: {colour: blue, material: plastic},
     pose: [4.15, 0.3, 0], extents: [0.35, 0.35, 0.6]}
  - {id: dining_table_1, category: dining_table, attributes: {colour: white, material: metal, size: small},
     pose: [3.3, 3.2, 0], extents: [0.9, 0.9, 0.75]}
  - {id: chair_1, category: chair, attributes: {colour: yellow, material: plastic},
     pose: [4.15, 3.2, 180], extents: [0.45, 0.45, 0.9]}
  - {id: chair_2, category: chair, attributes: {colour: red, material: plastic},
     pose: [3.3, 4.1, -90], extents: [0.45, 0.45, 0.9]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [4.48, 1.8, 180],
     extents: [0.1, 1.2, 1.2], elevation: 0.9}
  - {id: door_1, category: door, attributes: {colour: white, material: wood}, pose: [1.8, 4.48, -90],
     extents: [0.1, 0.9, 2.05]}
  - {id: milk_1, category: milk, attributes: {colour: white, material: paper},
     in: fridge_1, pose: [0.45, 4.3], extents: [0.1, 0.1, 0.25], elevation: 1.1}
  - {id: bottle_1, category: bottle, attributes: {colour: green, material: glass},
     in: fridge_1, pose: [0.45, 3.9], extents: [0.07, 0.07, 0.28], elevation: 0.8}
  - {id: cup_1, category: cup, attributes: {colour: red, material: ceramic, size: small},
     on: counter_1, pose: [0.45, 2.7], extents: [0.08, 0.08, 0.09]}
  - {id: glass_1, category: glass, attributes: {material: glass, size: small},
     on: counter_1, pose: [0.45, 2.9], extents: [0.08, 0.08, 0.12]}
  - {id: pan_1, category: pan, attributes: {colour: grey, material: metal},
     on: stove_1, pose: [0.35, 1.35], extents: [0.3, 0.3, 0.05]}
  - {id: kettle_1, category: kettle, attributes: {colour: black, material: plastic},
     on: counter_2, pose: [0.35, 0.25], extents: [0.15, 0.2, 0.22], state: {on: false}}
  - {id: bottle_2, category: bottle, attributes: {colour: brown, material: glass},
     on: counter_2, pose: [0.45, 0.65], extents: [0.07, 0.07, 0.28]}
  - {id: bowl_1, category: bowl, attributes: {colour: yellow, material: ceramic, size: small},
     on: cabinet_1, pose: [2.2, 0.4], extents: [0.15, 0.15, 0.07]}
  - {id: bowl_2, category: bowl, attributes: {colour: blue, material: ceramic, size: small},
     on: cabinet_1, pose: [2.55, 0.4], extents: [0.15, 0.15, 0.07]}
  - {id: plate_1, category: plate, attributes: {colour: white, material: ceramic},
     in: cabinet_1, pose: [2.4, 0.3], extents: [0.26, 0.26, 0.02], elevation: 0.45}
  - {id: plate_2, category: plate, attributes: {colour: white, material: ceramic},
     on: dining_table_1, pose: [3.5, 3.1], extents: [0.26, 0.26, 0.02]}
  - {id: apple_1, category: apple, attributes: {colour: red, size: small},
     on: dining_table_1, pose: [3.0, 2.95], extents: [0.08, 0.08, 0.08]}
  - {id: apple_2, category: apple, attributes: {colour: green, size: small},
     on: dining_table_1, pose: [3.15, 2.95], extents: [0.08, 0.08, 0.08]}
people:
  - {id: person_1, pose: [4.15, 3.2, 180], activity: eating, posture: sitting, attends_to: dining_table_1}
robot:
  pose: [1.8, 1.8, 0]
