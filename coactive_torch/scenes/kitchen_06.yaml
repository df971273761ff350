# A galley kitchen in the morning: soup warms on the stove, a bowl turns in the microwave, someone eats at the breakfast bar.
id: kitchen_06
room_type: kitchen
description: Two parallel counter runs on the south and north walls with a breakfast bar and two stools by the east window.
bounds: {x: [0.0, 6.5], y: [0.0, 4.0]}
objects:
  - {id: counter_1, category: counter, attributes: {colour: blue, material: wood},
     pose: [0.6, 0.3, 90], extents: [0.6, 1.2, 0.9]}
  - {id: sink_1, category: sink, attributes: {colour: silver, material: steel},
     pose: [1.6, 0.3, 90], extents: [0.6, 0.8, 0.9]}
  - {id: dishwasher_1, category: dishwasher, attributes: {colour: white, material: metal},
     pose: [2.3, 0.3, 90], extents: [0.6, 0.6, 0.85], state: {open: true}}
  - {id: counter_2, category: counter, attributes: {colour: blue, material: wood},
     pose: [3.3, 0.3, 90], extents: [0.6, 1.4, 0.9]}
  - {id: cabinet_1, category: cabinet, attributes: {colour: blue, material: wood},
     pose: [4.5, 0.3, 90], extents: [0.6, 1.0, 0.9], state: {open: false}}
  - {id: fridge_1, category: fridge, attributes: {colour: white, material: metal, size: large},
     pose: [0.4, 3.65, -90], extents: [0.7, 0.8, 1.8], state: {open: false}}
  - {id: counter_3, category: counter, attributes: {colour: white, material: wood},
     pose: [1.5, 3.7, -90], extents: [0.6, 1.4, 0.9]}
  - {id: microwave_1, category: microwave, attributes: {colour: silver, material: steel}, on: counter_3,
     pose: [1.2, 3.8, -90], extents: [0.35, 0.5, 0.3], state: {open: false, on: true}}
  - {id: stove_1, category: stove, attributes: {colour: black, material: steel},
     pose: [2.575, 3.7, -90], extents: [0.6, 0.75, 0.9], state: {on: true}}
  - {id: oven_1, category: oven, attributes: {colour: black, material: steel},
     pose: [3.25, 3.7, -90], extents: [0.6, 0.6, 0.9], state: {open: false, on: false}}
  - {id: counter_4, category: counter, attributes: {colour: white, material: wood},
     pose: [4.25, 3.7, -90], extents: [0.6, 1.4, 0.9]}
  - {id: coffee_maker_1, category: coffee_maker, attributes: {colour: red, material: plastic}, on: counter_4,
     pose: [4.7, 3.8, -90], extents: [0.25, 0.2, 0.35], state: {on: false}}
  - {id: kitchen_island_1, category: kitchen_island, attributes: {colour: brown, material: wood},
     pose: [5.6, 2.0, 0], extents: [0.6, 1.2, 0.9]}
  - {id: chair_1, category: chair, attributes: {colour: black, material: metal, size: small},
     pose: [6.2, 2.3, 180], extents: [0.45, 0.45, 0.75]}
  - {id: chair_2, category: chair, attributes: {colour: white, material: metal, size: small},
     pose: [6.2, 1.7, 180], extents: [0.45, 0.45, 0.75]}
  - {id: trash_can_1, category: trash_can, attributes: {colour: silver, material: steel},
     pose: [5.3, 0.3, 0], extents: [0.35, 0.35, 0.6]}
  - {id: plant_1, category: plant, attributes: {colour: green, size: medium},
     pose: [6.2, 3.7, 0], extents: [0.45, 0.45, 1.0]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [6.48, 2.0, 180],
     extents: [0.1, 1.4, 1.2], elevation: 0.9}
  - {id: door_1, category: door, attributes: {colour: white, material: wood}, pose: [0.02, 2.0, 0],
     extents: [0.1, 0.9, 2.05]}
  - {id: milk_1, category: milk, attributes: {colour: blue, material: paper},
     in: fridge_1, pose: [0.25, 3.6], extents: [0.1, 0.1, 0.25], elevation: 0.9}
  - {id: bottle_1, category: bottle, attributes: {colour: orange, material: plastic},
     in: fridge_1, pose: [0.6, 3.6], extents: [0.07, 0.07, 0.28], elevation: 0.9}
  - {id: apple_1, category: apple, attributes: {colour: red, size: small},
     in: fridge_1, pose: [0.42, 3.45], extents: [0.08, 0.08, 0.08], elevation: 1.15}
  - {id: bowl_1, category: bowl, attributes: {colour: white, material: ceramic, size: small},
     in: microwave_1, pose: [1.2, 3.8], extents: [0.15, 0.15, 0.07], elevation: 0.92}
  - {id: pot_1, category: pot, attributes: {colour: black, material: metal, size: medium},
     on: stove_1, pose: [2.6, 3.6], extents: [0.25, 0.25, 0.15]}
  - {id: mug_1, category: mug, attributes: {colour: blue, material: ceramic, size: small},
     on: counter_2, pose: [3.0, 0.45], extents: [0.09, 0.09, 0.11]}
  - {id: cup_1, category: cup, attributes: {colour: white, material: ceramic, size: small},
     on: counter_2, pose: [3.2, 0.45], extents: [0.08, 0.08, 0.09]}
  - {id: bottle_2, category: bottle, attributes: {colour: green, material: glass},
     on: counter_2, pose: [3.7, 0.4], extents: [0.07, 0.07, 0.28]}
  - {id: mug_2, category: mug, attributes: {colour: red, material: ceramic, size: small},
     on: counter_4, pose: [4.3, 3.55], extents: [0.09, 0.09, 0.11]}
  - {id: towel_1, category: towel, attributes: {colour: white, material: fabric},
     on: counter_1, pose: [0.8, 0.4], extents: [0.3, 0.2, 0.03]}
  - {id: plate_1, category: plate, attributes: {colour: blue, material: ceramic},
     on: kitchen_island_1, pose: [5.45, 2.3], extents: [0.26, 0.26, 0.02]}
  - {id: cup_2, category: cup, attributes: {colour: yellow, material: ceramic, size: small},
     on: kitchen_island_1, pose: [5.45, 1.65], extents: [0.08, 0.08, 0.09]}
  - {id: glass_1, category: glass, attributes: {material: glass, size: small},
     on: kitchen_island_1, pose: [5.45, 1.85], extents: [0.08, 0.08, 0.12]}
people:
  - {id: person_1, pose: [2.575, 2.85, 90], activity: cooking, posture: standing, attends_to: stove_1}
  - {id: person_2, pose: [6.2, 2.3, 180], activity: eating, posture: sitting, attends_to: kitchen_island_1}
robot:
  pose: [1.4, 2.0, 0]
