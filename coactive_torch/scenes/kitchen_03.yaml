# A large kitchen with a breakfast nook behind a partial partition: bread is baking, someone reads a magazine in the nook.
id: kitchen_03
room_type: kitchen
description: L-shaped counters on the north and east walls with fridge, sink, stove and a running oven; an island in the middle; a partition wall screens the breakfast nook in the west.
bounds: {x: [0.0, 7.0], y: [0.0, 6.0]}
walls:
  - {from: [3.0, 6.0], to: [3.0, 4.5]}
objects:
  - {id: fridge_1, category: fridge, attributes: {colour: silver, material: steel, size: large},
     pose: [3.45, 5.65, -90], extents: [0.7, 0.8, 1.8], state: {open: false}}
  - {id: counter_1, category: counter, attributes: {colour: grey, material: wood},
     pose: [4.35, 5.7, -90], extents: [0.6, 1.0, 0.9]}
  - {id: sink_1, category: sink, attributes: {colour: white, material: ceramic},
     pose: [5.25, 5.7, -90], extents: [0.6, 0.8, 0.9]}
  - {id: counter_2, category: counter, attributes: {colour: grey, material: wood},
     pose: [6.025, 5.7, -90], extents: [0.6, 0.75, 0.9]}
  - {id: counter_3, category: counter, attributes: {colour: grey, material: wood},
     pose: [6.7, 5.0, 180], extents: [0.6, 0.8, 0.9]}
  - {id: microwave_1, category: microwave, attributes: {colour: silver, material: steel}, on: counter_3,
     pose: [6.75, 5.0, 180], extents: [0.35, 0.5, 0.3], state: {open: false, on: false}}
  - {id: stove_1, category: stove, attributes: {colour: black, material: steel},
     pose: [6.7, 4.225, 180], extents: [0.6, 0.75, 0.9], state: {on: false}}
  - {id: oven_1, category: oven, attributes: {colour: black, material: steel},
     pose: [6.7, 3.55, 180], extents: [0.6, 0.6, 0.9], state: {open: false, on: true}}
  - {id: dishwasher_1, category: dishwasher, attributes: {colour: white, material: metal},
     pose: [6.7, 2.95, 180], extents: [0.6, 0.6, 0.85], state: {open: false}}
  - {id: counter_4, category: counter, attributes: {colour: grey, material: wood},
     pose: [6.7, 2.25, 180], extents: [0.6, 0.8, 0.9]}
  - {id: kitchen_island_1, category: kitchen_island, attributes: {colour: white, material: wood, size: large},
     pose: [4.4, 2.9, 0], extents: [1.6, 0.9, 0.9]}
  - {id: cabinet_1, category: cabinet, attributes: {colour: white, material: wood, size: large},
     pose: [5.0, 0.3, 90], extents: [0.6, 1.0, 2.0], state: {open: true}}
  - {id: trash_can_1, category: trash_can, attributes: {colour: grey, material: plastic},
     pose: [6.7, 0.3, 0], extents: [0.35, 0.35, 0.6]}
  - {id: dining_table_1, category: dining_table, attributes: {colour: brown, material: wood, size: small},
     pose: [1.4, 4.6, 0], extents: [1.0, 1.0, 0.75]}
  - {id: chair_1, category: chair, attributes: {colour: brown, material: wood},
     pose: [1.4, 5.55, -90], extents: [0.45, 0.45, 0.9]}
  - {id: chair_2, category: chair, attributes: {colour: black, material: metal},
     pose: [0.45, 4.6, 0], extents: [0.45, 0.45, 0.9]}
  - {id: plant_1, category: plant, attributes: {colour: green, size: large},
     pose: [0.35, 3.2, 0], extents: [0.5, 0.5, 1.3]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [0.02, 4.6, 0],
     extents: [0.1, 1.2, 1.2], elevation: 0.9}
  - {id: window_2, category: window, attributes: {colour: white}, pose: [2.0, 0.02, 90],
     extents: [0.1, 1.4, 1.2], elevation: 0.9}
  - {id: door_1, category: door, attributes: {colour: brown, material: wood}, pose: [0.02, 1.5, 0],
     extents: [0.1, 0.9, 2.05]}
  - {id: milk_1, category: milk, attributes: {colour: white, material: paper},
     in: fridge_1, pose: [3.35, 5.55], extents: [0.1, 0.1, 0.25], elevation: 1.0}
  - {id: apple_1, category: apple, attributes: {colour: red, size: small},
     in: fridge_1, pose: [3.6, 5.5], extents: [0.08, 0.08, 0.08], elevation: 0.8}
  - {id: apple_2, category: apple, attributes: {colour: green, size: small},
     in: fridge_1, pose: [3.6, 5.7], extents: [0.08, 0.08, 0.08], elevation: 0.8}
  - {id: pot_1, category: pot, attributes: {colour: red, material: metal, size: large},
     on: stove_1, pose: [6.6, 4.2], extents: [0.3, 0.3, 0.18]}
  - {id: kettle_1, category: kettle, attributes: {colour: white, material: plastic},
     on: counter_4, pose: [6.6, 2.4], extents: [0.15, 0.2, 0.22], state: {on: true}}
  - {id: bottle_1, category: bottle, attributes: {colour: brown, material: glass},
     on: counter_4, pose: [6.6, 2.0], extents: [0.07, 0.07, 0.28]}
  - {id: mug_1, category: mug, attributes: {colour: green, material: ceramic, size: small},
     on: kitchen_island_1, pose: [4.0, 3.2], extents: [0.09, 0.09, 0.11]}
  - {id: cup_1, category: cup, attributes: {colour: white, material: ceramic, size: small},
     on: kitchen_island_1, pose: [4.25, 3.2], extents: [0.08, 0.08, 0.09]}
  - {id: bowl_1, category: bowl, attributes: {colour: yellow, material: ceramic, size: large},
     on: kitchen_island_1, pose: [4.8, 2.65], extents: [0.25, 0.25, 0.1]}
  - {id: banana_1, category: banana, attributes: {colour: yellow},
     on: kitchen_island_1, pose: [4.9, 3.2], extents: [0.2, 0.06, 0.05]}
  - {id: box_1, category: box, attributes: {colour: orange, material: paper, size: medium},
     in: cabinet_1, pose: [4.8, 0.35], extents: [0.25, 0.15, 0.3], elevation: 0.95}
  - {id: bowl_2, category: bowl, attributes: {colour: white, material: glass, size: small},
     in: cabinet_1, pose: [5.2, 0.35], extents: [0.15, 0.15, 0.07], elevation: 0.95}
  - {id: magazine_1, category: magazine, attributes: {colour: red, material: paper},
     on: dining_table_1, pose: [1.6, 4.85], extents: [0.21, 0.28, 0.01]}
  - {id: glass_1, category: glass, attributes: {material: glass, size: small},
     on: dining_table_1, pose: [1.75, 4.35], extents: [0.08, 0.08, 0.12]}
  - {id: plate_1, category: plate, attributes: {colour: blue, material: ceramic},
     on: dining_table_1, pose: [1.3, 4.3], extents: [0.26, 0.26, 0.02]}
people:
  - {id: person_1, pose: [5.9, 3.55, 0], activity: cooking, posture: standing, attends_to: oven_1}
  - {id: person_2, pose: [1.4, 5.55, -90], activity: reading, posture: sitting, attends_to: magazine_1}
robot:
  pose: [2.2, 2.0, 0]
