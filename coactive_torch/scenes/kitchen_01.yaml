# A compact kitchen at dinner time: someone cooks at the stove, milk and an apple wait in the closed fridge.
id: kitchen_01
room_type: kitchen
description: One counter run along the south wall (fridge, counter, sink, dishwasher, stove, counter), an island in the middle and an open cabinet on the east wall.
bounds: {x: [0.0, 5.0], y: [0.0, 4.0]}
objects:
  - {id: fridge_1, category: fridge, attributes: {colour: silver, material: steel, size: large},
     pose: [0.4, 0.35, 90], extents: [0.7, 0.8, 1.8], state: {open: false}}
  - {id: counter_1, category: counter, attributes: {colour: white, material: wood},
     pose: [1.4, 0.3, 90], extents: [0.6, 1.2, 0.9]}
  - {id: sink_1, category: sink, attributes: {colour: silver, material: steel},
     pose: [2.4, 0.3, 90], extents: [0.6, 0.8, 0.9]}
  - {id: dishwasher_1, category: dishwasher, attributes: {colour: white, material: metal},
     pose: [3.1, 0.3, 90], extents: [0.6, 0.6, 0.85], state: {open: false}}
  - {id: stove_1, category: stove, attributes: {colour: black, material: steel},
     pose: [3.775, 0.3, 90], extents: [0.6, 0.75, 0.9], state: {on: true}}
  - {id: counter_2, category: counter, attributes: {colour: white, material: wood},
     pose: [4.575, 0.3, 90], extents: [0.6, 0.85, 0.9]}
  - {id: microwave_1, category: microwave, attributes: {colour: white, material: metal, size: small}, on: counter_2,
     pose: [4.6, 0.2, 90], extents: [0.35, 0.5, 0.3], state: {open: false, on: false}}
  - {id: cabinet_1, category: cabinet, attributes: {colour: white, material: wood},
     pose: [4.7, 2.5, 180], extents: [0.6, 1.0, 0.9], state: {open: true}}
  - {id: kitchen_island_1, category: kitchen_island, attributes: {colour: grey, material: wood, size: large},
     pose: [2.4, 2.4, 0], extents: [1.6, 0.8, 0.9]}
  - {id: trash_can_1, category: trash_can, attributes: {colour: silver, material: steel},
     pose: [0.3, 3.7, 0], extents: [0.35, 0.35, 0.6]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [2.4, 3.98, -90],
     extents: [0.1, 1.4, 1.1], elevation: 1.0}
  - {id: door_1, category: door, attributes: {colour: white, material: wood}, pose: [0.02, 2.2, 0],
     extents: [0.1, 0.9, 2.05]}
  - {id: milk_1, category: milk, attributes: {colour: white, material: paper},
     in: fridge_1, pose: [0.3, 0.45], extents: [0.1, 0.1, 0.25], elevation: 0.9}
  - {id: apple_1, category: apple, attributes: {colour: red, size: small},
     in: fridge_1, pose: [0.55, 0.5], extents: [0.08, 0.08, 0.08], elevation: 0.9}
  - {id: pot_1, category: pot, attributes: {colour: silver, material: steel, size: medium},
     on: stove_1, pose: [3.75, 0.35], extents: [0.25, 0.25, 0.15]}
  - {id: kettle_1, category: kettle, attributes: {colour: red, material: metal},
     on: counter_1, pose: [1.1, 0.35], extents: [0.2, 0.15, 0.22], state: {on: false}}
  - {id: bottle_1, category: bottle, attributes: {colour: yellow, material: glass},
     on: counter_1, pose: [1.75, 0.45], extents: [0.07, 0.07, 0.28]}
  - {id: mug_1, category: mug, attributes: {colour: red, material: ceramic, size: small},
     on: kitchen_island_1, pose: [2.0, 2.15], extents: [0.09, 0.09, 0.11]}
  - {id: mug_2, category: mug, attributes: {colour: blue, material: ceramic, size: small},
     on: kitchen_island_1, pose: [2.3, 2.15], extents: [0.09, 0.09, 0.11]}
  - {id: cup_1, category: cup, attributes: {colour: white, material: ceramic, size: small},
     on: kitchen_island_1, pose: [2.55, 2.15], extents: [0.08, 0.08, 0.09]}
  - {id: bowl_1, category: bowl, attributes: {colour: green, material: ceramic, size: medium},
     on: kitchen_island_1, pose: [2.9, 2.6], extents: [0.18, 0.18, 0.08]}
  - {id: banana_1, category: banana, attributes: {colour: yellow, size: small},
     on: kitchen_island_1, pose: [1.9, 2.65], extents: [0.2, 0.06, 0.05]}
  - {id: plate_1, category: plate, attributes: {colour: white, material: ceramic},
     in: cabinet_1, pose: [4.65, 2.3], extents: [0.26, 0.26, 0.02], elevation: 0.45}
  - {id: bowl_2, category: bowl, attributes: {colour: white, material: ceramic, size: small},
     on: cabinet_1, pose: [4.6, 2.75], extents: [0.15, 0.15, 0.07]}
people:
  - {id: person_1, pose: [3.8, 1.0, -90], activity: cooking, posture: standing, attends_to: stove_1}
robot:
  pose: [0.9, 2.0, 0]
