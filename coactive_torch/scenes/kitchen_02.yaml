# A kitchen with a dining table: one person fries something at the stove while another eats.
id: kitchen_02
room_type: kitchen
description: Counter run on the north wall with fridge, stove, microwave, sink and open dishwasher; a dining table in the south half and a cabinet with a coffee maker on the east wall.
bounds: {x: [0.0, 6.0], y: [0.0, 5.0]}
objects:
  - {id: fridge_1, category: fridge, attributes: {colour: white, material: metal, size: large},
     pose: [0.4, 4.65, -90], extents: [0.7, 0.8, 1.8], state: {open: false}}
  - {id: counter_1, category: counter, attributes: {colour: black, material: wood},
     pose: [1.3, 4.7, -90], extents: [0.6, 1.0, 0.9]}
  - {id: stove_1, category: stove, attributes: {colour: white, material: steel},
     pose: [2.175, 4.7, -90], extents: [0.6, 0.75, 0.9], state: {on: true}}
  - {id: counter_2, category: counter, attributes: {colour: black, material: wood},
     pose: [3.25, 4.7, -90], extents: [0.6, 1.4, 0.9]}
  - {id: microwave_1, category: microwave, attributes: {colour: black, material: metal}, on: counter_2,
     pose: [3.68, 4.8, -90], extents: [0.35, 0.5, 0.3], state: {open: false, on: false}}
  - {id: sink_1, category: sink, attributes: {colour: silver, material: steel},
     pose: [4.35, 4.7, -90], extents: [0.6, 0.8, 0.9]}
  - {id: dishwasher_1, category: dishwasher, attributes: {colour: silver, material: steel},
     pose: [5.05, 4.7, -90], extents: [0.6, 0.6, 0.85], state: {open: true}}
  - {id: counter_3, category: counter, attributes: {colour: black, material: wood},
     pose: [5.675, 4.7, -90], extents: [0.6, 0.65, 0.9]}
  - {id: cabinet_1, category: cabinet, attributes: {colour: brown, material: wood},
     pose: [5.7, 2.8, 180], extents: [0.6, 1.2, 0.9], state: {open: true}}
  - {id: coffee_maker_1, category: coffee_maker, attributes: {colour: black, material: plastic}, on: cabinet_1,
     pose: [5.75, 3.2, 180], extents: [0.25, 0.2, 0.35], state: {on: true}}
  - {id: dining_table_1, category: dining_table, attributes: {colour: white, material: wood},
     pose: [2.5, 1.6, 0], extents: [1.4, 0.8, 0.75]}
  - {id: chair_1, category: chair, attributes: {colour: white, material: wood},
     pose: [2.15, 0.75, 90], extents: [0.45, 0.45, 0.9]}
  - {id: chair_2, category: chair, attributes: {colour: white, material: wood},
     pose: [2.85, 0.75, 90], extents: [0.45, 0.45, 0.9]}
  - {id: chair_3, category: chair, attributes: {colour: blue, material: wood},
     pose: [1.35, 1.6, 0], extents: [0.45, 0.45, 0.9]}
  - {id: trash_can_1, category: trash_can, attributes: {colour: black, material: plastic},
     pose: [0.3, 0.3, 0], extents: [0.4, 0.4, 0.6]}
  - {id: plant_1, category: plant, attributes: {colour: green, size: medium},
     pose: [5.7, 0.3, 0], extents: [0.45, 0.45, 1.0]}
  - {id: window_1, category: window, attributes: {colour: white}, pose: [4.3, 0.02, 90],
     extents: [0.1, 1.6, 1.2], elevation: 0.9}
  - {id: pan_1, category: pan, attributes: {colour: black, material: metal},
     on: stove_1, pose: [2.2, 4.65], extents: [0.3, 0.3, 0.05]}
  - {id: kettle_1, category: kettle, attributes: {colour: silver, material: steel},
     on: counter_1, pose: [1.05, 4.6], extents: [0.2, 0.15, 0.22], state: {on: false}}
  - {id: bottle_1, category: bottle, attributes: {colour: green, material: glass},
     on: counter_1, pose: [1.5, 4.6], extents: [0.07, 0.07, 0.28]}
  - {id: mug_1, category: mug, attributes: {colour: red, material: ceramic, size: small},
     on: counter_3, pose: [5.5, 4.55], extents: [0.09, 0.09, 0.11]}
  - {id: mug_2, category: mug, attributes: {colour: white, material: ceramic, size: small},
     on: counter_3, pose: [5.8, 4.55], extents: [0.09, 0.09, 0.11]}
  - {id: milk_1, category: milk, attributes: {colour: white, material: plastic},
     in: fridge_1, pose: [0.4, 4.55], extents: [0.1, 0.1, 0.25], elevation: 1.0}
  - {id: bowl_1, category: bowl, attributes: {colour: white, material: ceramic, size: small},
     in: cabinet_1, pose: [5.7, 2.6], extents: [0.15, 0.15, 0.07], elevation: 0.45}
  - {id: bowl_2, category: bowl, attributes: {colour: blue, material: ceramic, size: small},
     in: cabinet_1, pose: [5.7, 2.9], extents: [0.15, 0.15, 0.07], elevation: 0.45}
  - {id: mug_3, category: mug, attributes: {colour: black, material: ceramic, size: small},
     on: cabinet_1, pose: [5.6, 2.85], extents: [0.09, 0.09, 0.11]}
  - {id: plate_1, category: plate, attributes: {colour: white, material: ceramic},
     on: dining_table_1, pose: [2.0, 1.75], extents: [0.26, 0.26, 0.02]}
  - {id: glass_1, category: glass, attributes: {material: glass, size: small},
     on: dining_table_1, pose: [2.3, 1.85], extents: [0.08, 0.08, 0.12]}
  - {id: cup_1, category: cup, attributes: {colour: yellow, material: ceramic, size: small},
     on: dining_table_1, pose: [2.5, 1.85], extents: [0.08, 0.08, 0.09]}
  - {id: apple_1, category: apple, attributes: {colour: green, size: small},
     on: dining_table_1, pose: [3.0, 1.8], extents: [0.08, 0.08, 0.08]}
people:
  - {id: person_1, pose: [2.175, 3.85, 90], activity: cooking, posture: standing, attends_to: stove_1}
  - {id: person_2, pose: [1.35, 1.6, 0], activity: eating, posture: sitting, attends_to: dining_table_1}
robot:
  pose: [4.3, 2.3, 180]
