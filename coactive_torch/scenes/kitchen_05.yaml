# A big family kitchen-diner: dinner is on the stove while someone works on a laptop at the dining table.
id: kitchen_05
room_type: kitchen
description: Long counter run on the north wall, island in the middle, a partition wall half-screening the dining table in the south-east, recycling bins by the west wall.
bounds: {x: [0.0, 8.0], y: [0.0, 7.0]}
walls:
  - {from: [8.0, 3.2], to: [5.8, 3.2]}
objects:
  - {id: fridge_1, category: fridge, attributes: {colour: black, material: steel, size: large},
     pose: [0.4, 6.65, -90], extents: [0.7, 0.8, 1.8], state: {open: false}}
  - {id: cabinet_1, category: cabinet, attributes: {colour: white, material: wood, size: large},
     pose: [1.3, 6.7, -90], extents: [0.6, 1.0, 2.1], state: {open: false}}
  - {id: counter_1, category: counter, attributes: {colour: white, material: wood},
     pose: [2.5, 6.7, -90], extents: [0.6, 1.4, 0.9]}
  - {id: coffee_maker_1, category: coffee_maker, attributes: {colour: silver, material: steel}, on: counter_1,
     pose: [2.0, 6.8, -90], extents: [0.25, 0.2, 0.35], state: {on: true}}
  - {id: sink_1, category: sink, attributes: {colour: silver, material: steel},
     pose: [3.6, 6.7, -90], extents: [0.6, 0.8, 0.9]}
  - {id: dishwasher_1, category: dishwasher, attributes: {colour: silver, material: steel},
     pose: [4.3, 6.7, -90], extents: [0.6, 0.6, 0.85], state: {open: false}}
  - {id: counter_2, category: counter, attributes: {colour: white, material: wood},
     pose: [5.05, 6.7, -90], extents: [0.6, 0.9, 0.9]}
  - {id: stove_1, category: stove, attributes: {colour: silver, material: steel},
     pose: [5.875, 6.7, -90], extents: [0.6, 0.75, 0.9], state: {on: true}}
  - {id: oven_1, category: oven, attributes: {colour: silver, material: steel},
     pose: [6.55, 6.7, -90], extents: [0.6, 0.6, 0.9], state: {open: false, on: false}}
  - {id: counter_3, category: counter, attributes: {colour: white, material: wood},
     pose: [7.425, 6.7, -90], extents: [0.6, 1.15, 0.9]}
  - {id: microwave_1, category: microwave, attributes: {colour: black, material: metal}, on: counter_3,
     pose: [7.6, 6.8, -90], extents: [0.35, 0.5, 0.3], state: {open: false, on: false}}
  - {id: kitchen_island_1, category: kitchen_island, attributes: {colour: black, material: wood, size: large},
     pose: [3.5, 4.6, 0], extents: [2.0, 1.0, 0.92]}
  - {id: dining_table_1, category: dining_table, attributes: {colour: brown, material: wood, size: large},
     pose: [6.2, 1.6, 0], extents: [1.8, 1.0, 0.76]}
  - {id: chair_1, category: chair, attributes: {colour: black, material: metal},
     pose: [5.8, 0.6, 90], extents: [0.45, 0.45, 0.9]}
  - {id: chair_2, category: chair, attributes: {colour: black, material: metal},
     pose: [6.6, 0.6, 90], extents: [0.45, 0.45, 0.9]}
  - {id: chair_3, category: chair, attributes: {colour: black, material: metal},
     pose: [7.55, 1.6, 180], extents: [0.45, 0.45, 0.9]}
  - {id: cabinet_2, category: cabinet, attributes: {colour: grey, material: wood},
     pose: [2.0, 0.3, 90], extents: [0.6, 1.2, 0.9], state: {open: true}}
  - {id: trash_can_1, category: trash_can, attributes: {colour: green, material: plastic},
     pose: [0.3, 3.0, 0], extents: [0.4, 0.4, 0.65]}
  - {id: trash_can_2, category: trash_can, attributes: {colour: blue, material: plastic},
     pose: [0.3, 3.55, 0], extents: [0.4, 0.4, 0.65]}
  - {id: plant_1, category: plant, attributes: {colour: green, size: large},
     pose: [0.4, 0.4, 0], extents: [0.5, 0.5, 1.4]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [3.8, 0.02, 90],
     extents: [0.1, 2.0, 1.2], elevation: 0.9}
  - {id: window_2, category: window, attributes: {colour: white}, pose: [7.98, 1.6, 180],
     extents: [0.1, 1.4, 1.2], elevation: 0.9}
  - {id: door_1, category: door, attributes: {colour: white, material: wood}, pose: [0.02, 1.5, 0],
     extents: [0.1, 0.9, 2.05]}
  - {id: milk_1, category: milk, attributes: {colour: white, material: paper},
     in: fridge_1, pose: [0.3, 6.6], extents: [0.1, 0.1, 0.25], elevation: 1.0}
  - {id: bottle_1, category: bottle, attributes: {colour: blue, material: plastic},
     in: fridge_1, pose: [0.55, 6.55], extents: [0.07, 0.07, 0.28], elevation: 0.75}
  - {id: box_1, category: box, attributes: {colour: red, material: paper, size: medium},
     in: cabinet_1, pose: [1.1, 6.7], extents: [0.25, 0.15, 0.3], elevation: 1.0}
  - {id: box_2, category: box, attributes: {colour: yellow, material: paper, size: medium},
     in: cabinet_1, pose: [1.5, 6.7], extents: [0.25, 0.15, 0.3], elevation: 1.0}
  - {id: mug_1, category: mug, attributes: {colour: black, material: ceramic, size: small},
     on: counter_1, pose: [2.3, 6.55], extents: [0.09, 0.09, 0.11]}
  - {id: mug_2, category: mug, attributes: {colour: white, material: ceramic, size: small},
     on: counter_1, pose: [2.5, 6.55], extents: [0.09, 0.09, 0.11]}
  - {id: pot_1, category: pot, attributes: {colour: silver, material: steel, size: medium},
     on: stove_1, pose: [5.7, 6.6], extents: [0.25, 0.25, 0.15]}
  - {id: pan_1, category: pan, attributes: {colour: black, material: metal},
     on: stove_1, pose: [6.05, 6.6], extents: [0.28, 0.28, 0.05]}
  - {id: bowl_1, category: bowl, attributes: {colour: orange, material: ceramic, size: small},
     on: counter_3, pose: [7.1, 6.55], extents: [0.15, 0.15, 0.07]}
  - {id: cup_1, category: cup, attributes: {colour: white, material: ceramic, size: small},
     on: kitchen_island_1, pose: [2.8, 4.25], extents: [0.08, 0.08, 0.09]}
  - {id: glass_1, category: glass, attributes: {material: glass, size: medium},
     on: kitchen_island_1, pose: [3.0, 4.25], extents: [0.08, 0.08, 0.14]}
  - {id: bowl_2, category: bowl, attributes: {colour: green, material: glass, size: large},
     on: kitchen_island_1, pose: [3.8, 4.9], extents: [0.28, 0.28, 0.1]}
  - {id: banana_1, category: banana, attributes: {colour: yellow},
     on: kitchen_island_1, pose: [4.2, 4.3], extents: [0.2, 0.06, 0.05]}
  - {id: plate_1, category: plate, attributes: {colour: white, material: ceramic},
     in: cabinet_2, pose: [1.8, 0.3], extents: [0.26, 0.26, 0.02], elevation: 0.45}
  - {id: vase_1, category: vase, attributes: {colour: red, material: ceramic, size: medium},
     on: cabinet_2, pose: [2.3, 0.35], extents: [0.14, 0.14, 0.3]}
  - {id: laptop_1, category: laptop, attributes: {colour: silver, material: metal},
     on: dining_table_1, pose: [6.85, 1.75], extents: [0.23, 0.33, 0.02], state: {on: true}}
  - {id: mug_3, category: mug, attributes: {colour: red, material: ceramic, size: small},
     on: dining_table_1, pose: [6.55, 1.95], extents: [0.09, 0.09, 0.11]}
  - {id: phone_1, category: phone, attributes: {colour: black, material: glass},
     on: dining_table_1, pose: [5.55, 1.5], extents: [0.15, 0.07, 0.01]}
people:
  - {id: person_1, pose: [5.875, 5.85, 90], activity: cooking, posture: standing, attends_to: stove_1}
  - {id: person_2, pose: [7.55, 1.6, 180], activity: working, posture: sitting, attends_to: laptop_1}
robot:
  pose: [4.0, 2.5, 90]
