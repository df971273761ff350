# wild.yaml: gold goals annotated by tools/annotate_goals.py; this file is the source of truth.
#
# The wild set: held-out crowd-style phrasing over the shipped scenes:
# typos, unknown synonyms, relations, conditionals, plurals, nouns used as verbs, negation,
# landmark-less goals, verbs a parser may read as nouns, chatty and terse requests, and
# out-of-vocabulary requests whose gold is empty (the right answer is to do nothing).
# Written before any tuning, independently of the grounder's lexicon. Never train on it or
# tune against it: it measures how grounding generalises to phrasing it has not seen.
# A conditional's gold follows the scene's state: the action if the condition holds, else [].
# Tags name the classes (coactive_torch/data/instructions.py, TAGS); notes give judgement calls.
# Load it with data.instruction_files / --instructions; it is not part of the default dataset.
split: test
description: "Held-out crowd phrasing: never trained on or tuned against."
instructions:
  - id: wi_001
    scene: bedroom_01
    text: "pls swtich off the lamp by the glass"
    tags: [typo, relation]
    gold:
      - {action: "NAVIGATE(lamp_2)", goal: [3.7, 3.63]}
      - {action: "TURN_OFF(lamp_2)", goal: [3.7, 4.35, 0.97]}
  - id: wi_002
    scene: kitchen_01
    text: "put the bananna in the bin"
    tags: [typo]
    gold:
      - {action: "NAVIGATE(banana_1)", goal: [1.9, 3.22]}
      - {action: "PICK(banana_1)", goal: [1.9, 2.65, 0.925]}
      - {action: "NAVIGATE(trash_can_1)", goal: [0.895, 3.7]}
      - {action: "PLACE(banana_1,in,trash_can_1)", goal: [0.3, 3.7, 0.3]}
  - id: wi_003
    scene: living_room_02
    text: "bring the magazene over to the sofa"
    tags: [typo]
    gold:
      - {action: "NAVIGATE(magazine_1)", goal: [1.98, 3.08]}
      - {action: "PICK(magazine_1)", goal: [2.6, 3.08, 0.425]}
      - {action: "NAVIGATE(sofa_1)", goal: [3.171, 2.445]}
      - {action: "PLACE(magazine_1,on,sofa_1)", goal: [2.99, 1.685, 0.93]}
  - id: wi_004
    scene: kitchen_02
    text: "opne the microwve"
    tags: [typo, terse]
    gold:
      - {action: "NAVIGATE(microwave_1)", goal: [3.67, 3.98]}
      - {action: "OPEN(microwave_1)", goal: [3.68, 4.595, 1.08]}
  - id: wi_005
    scene: bedroom_04
    text: "can u turn of the televison"
    tags: [typo, unknown_synonym]
    gold:
      - {action: "NAVIGATE(tv_1)", goal: [6.08, 2.75]}
      - {action: "TURN_OFF(tv_1)", goal: [6.73, 2.75, 1.4]}
  - id: wi_006
    scene: kitchen_04
    text: "put the yelow bowl in the sinkk"
    tags: [typo]
    gold:
      - {action: "NAVIGATE(bowl_1)", goal: [2.267, 1.02]}
      - {action: "PICK(bowl_1)", goal: [2.2, 0.4, 0.935]}
      - {action: "NAVIGATE(sink_1)", goal: [1.02, 1.967]}
      - {action: "PLACE(bowl_1,in,sink_1)", goal: [0.35, 2.1, 0.45]}
  - id: wi_007
    scene: living_room_05
    text: "tunr on the blakc lamp"
    tags: [typo]
    gold:
      - {action: "NAVIGATE(lamp_2)", goal: [5.245, 0.392]}
      - {action: "TURN_ON(lamp_2)", goal: [4.65, 0.2, 1.12]}
  - id: wi_008
    scene: bedroom_03
    text: "put the red toy on the bedd"
    tags: [typo]
    gold:
      - {action: "NAVIGATE(toy_1)", goal: [3.68, 2.25]}
      - {action: "PICK(toy_1)", goal: [4.25, 2.25, 1.05]}
      - {action: "NAVIGATE(bed_1)", goal: [2.32, 3.485]}
      - {action: "PLACE(toy_1,on,bed_1)", goal: [1.56, 3.485, 0.58]}
  - id: wi_009
    scene: kitchen_03
    text: "grab the brwon bottle and put it in the sikn"
    tags: [typo]
    gold:
      - {action: "NAVIGATE(bottle_1)", goal: [5.98, 2.117]}
      - {action: "PICK(bottle_1)", goal: [6.6, 2.0, 1.04]}
      - {action: "NAVIGATE(sink_1)", goal: [5.117, 4.98]}
      - {action: "PLACE(bottle_1,in,sink_1)", goal: [5.25, 5.65, 0.45]}
  - id: wi_010
    scene: living_room_04
    text: "switch the television off please"
    tags: [unknown_synonym]
    gold:
      - {action: "NAVIGATE(tv_1)", goal: [0.87, 5.0]}
      - {action: "TURN_OFF(tv_1)", goal: [0.28, 5.0, 1.3]}
  - id: wi_011
    scene: living_room_03
    text: "put the red cushion on the low table"
    tags: [unknown_synonym]
    note: "low table: the coffee table"
    gold:
      - {action: "NAVIGATE(pillow_1)", goal: [1.37, 1.9]}
      - {action: "PICK(pillow_1)", goal: [0.6, 1.9, 0.925]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [1.305, 2.6]}
      - {action: "PLACE(pillow_1,on,coffee_table_1)", goal: [1.985, 2.61, 0.5]}
  - id: wi_012
    scene: bedroom_02
    text: "put the book from the desk on the bedside cabinet with the white light on it"
    tags: [unknown_synonym]
    gold:
      - {action: "NAVIGATE(book_1)", goal: [4.88, 3.38]}
      - {action: "PICK(book_1)", goal: [5.5, 3.65, 0.77]}
      - {action: "NAVIGATE(nightstand_2)", goal: [0.87, 2.035]}
      - {action: "PLACE(book_1,on,nightstand_2)", goal: [0.21, 2.035, 0.63]}
  - id: wi_013
    scene: kitchen_05
    text: "could the orange bowl go in the basin"
    tags: [unknown_synonym]
    gold:
      - {action: "NAVIGATE(bowl_1)", goal: [7.1, 5.98]}
      - {action: "PICK(bowl_1)", goal: [7.1, 6.55, 0.935]}
      - {action: "NAVIGATE(sink_1)", goal: [3.467, 5.98]}
      - {action: "PLACE(bowl_1,in,sink_1)", goal: [3.6, 6.65, 0.45]}
  - id: wi_014
    scene: kitchen_03
    text: "stick the banana in the icebox"
    tags: [unknown_synonym]
    gold:
      - {action: "NAVIGATE(banana_1)", goal: [4.88, 3.77]}
      - {action: "PICK(banana_1)", goal: [4.9, 3.2, 0.925]}
      - {action: "NAVIGATE(fridge_1)", goal: [3.45, 4.88]}
      - {action: "OPEN(fridge_1)", goal: [3.45, 5.27, 1.08]}
      - {action: "PLACE(banana_1,in,fridge_1)", goal: [3.45, 5.55, 0.9]}
  - id: wi_015
    scene: living_room_01
    text: "put the clicker on the table in front of the sofa"
    tags: [unknown_synonym]
    note: "the table in front of the sofa: the coffee table"
    gold:
      - {action: "NAVIGATE(remote_1)", goal: [2.47, 1.75]}
      - {action: "PICK(remote_1)", goal: [1.7, 1.75, 0.865]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [3.72, 2.5]}
      - {action: "PLACE(remote_1,on,coffee_table_1)", goal: [3.01, 2.51, 0.53]}
  - id: wi_016
    scene: kitchen_03
    text: "turn the hob on"
    tags: [unknown_synonym]
    gold:
      - {action: "NAVIGATE(stove_1)", goal: [5.98, 4.35]}
      - {action: "TURN_ON(stove_1)", goal: [6.38, 4.225, 0.85]}
  - id: wi_017
    scene: bedroom_05
    text: "the green towel should go on the chest of drawers"
    tags: [unknown_synonym]
    gold:
      - {action: "NAVIGATE(towel_1)", goal: [1.02, 1.35]}
      - {action: "OPEN(wardrobe_1)", goal: [0.63, 1.5, 1.2]}
      - {action: "PICK(towel_1)", goal: [0.35, 1.15, 1.025]}
      - {action: "NAVIGATE(dresser_1)", goal: [1.59, 0.92]}
      - {action: "PLACE(towel_1,on,dresser_1)", goal: [1.59, 0.26, 0.93]}
  - id: wi_018
    scene: kitchen_06
    text: "put the yellow cup on the worktop by the coffee machine"
    tags: [unknown_synonym, relation]
    gold:
      - {action: "NAVIGATE(cup_2)", goal: [4.88, 1.65]}
      - {action: "PICK(cup_2)", goal: [5.45, 1.65, 0.945]}
      - {action: "NAVIGATE(counter_4)", goal: [4.26, 2.98]}
      - {action: "PLACE(cup_2,on,counter_4)", goal: [4.26, 3.69, 0.98]}
  - id: wi_019
    scene: living_room_04
    text: "move the white cup from the table where they're eating to the little table by the armchair"
    tags: [unknown_synonym, relation]
    note: "which table by context: dining table to side table"
    gold:
      - {action: "NAVIGATE(cup_1)", goal: [6.26, 4.63]}
      - {action: "PICK(cup_1)", goal: [6.35, 5.2, 0.805]}
      - {action: "NAVIGATE(side_table_1)", goal: [4.31, 1.07]}
      - {action: "PLACE(cup_1,on,side_table_1)", goal: [4.31, 0.26, 0.63]}
  - id: wi_020
    scene: kitchen_01
    text: "take the blue mug to the sink"
    tags: [relation]
    note: "to the sink: near it, not in it"
    gold:
      - {action: "NAVIGATE(mug_2)", goal: [2.24, 1.58]}
      - {action: "PICK(mug_2)", goal: [2.3, 2.15, 0.955]}
      - {action: "NAVIGATE(sink_1)", goal: [2.0, 1.02]}
      - {action: "PLACE(mug_2,near,sink_1)", goal: [1.8, 0.3, 0.95]}
  - id: wi_021
    scene: kitchen_03
    text: "leave the banana beside the kettle"
    tags: [relation]
    gold:
      - {action: "NAVIGATE(banana_1)", goal: [4.88, 3.77]}
      - {action: "PICK(banana_1)", goal: [4.9, 3.2, 0.925]}
      - {action: "NAVIGATE(kettle_1)", goal: [5.98, 2.383]}
      - {action: "PLACE(banana_1,near,kettle_1)", goal: [6.6, 2.7, 1.17]}
  - id: wi_022
    scene: bedroom_04
    text: "put the keys down by the glass"
    tags: [relation]
    gold:
      - {action: "NAVIGATE(keys_1)", goal: [6.08, 3.45]}
      - {action: "PICK(keys_1)", goal: [6.6, 3.45, 0.81]}
      - {action: "NAVIGATE(glass_1)", goal: [6.283, 1.02]}
      - {action: "PLACE(keys_1,near,glass_1)", goal: [6.05, 0.69, 0.72]}
  - id: wi_023
    scene: kitchen_02
    text: "the yellow cup goes next to the kettle"
    tags: [relation]
    gold:
      - {action: "NAVIGATE(cup_1)", goal: [2.92, 2.42]}
      - {action: "PICK(cup_1)", goal: [2.5, 1.85, 0.795]}
      - {action: "NAVIGATE(kettle_1)", goal: [1.05, 3.98]}
      - {action: "PLACE(cup_1,near,kettle_1)", goal: [1.05, 4.875, 1.17]}
  - id: wi_024
    scene: living_room_05
    text: "move the green mug so its beside the lamp that's on"
    tags: [relation]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [3.275, 2.72]}
      - {action: "PICK(mug_1)", goal: [3.15, 2.1, 0.475]}
      - {action: "NAVIGATE(lamp_1)", goal: [0.755, 0.392]}
      - {action: "PLACE(mug_1,near,lamp_1)", goal: [1.35, 0.525, 1.15]}
  - id: wi_025
    scene: bedroom_02
    text: "bring the clock over and put it next to the laptop"
    tags: [relation]
    gold:
      - {action: "NAVIGATE(clock_1)", goal: [3.7, 4.08]}
      - {action: "PICK(clock_1)", goal: [3.7, 4.7, 0.925]}
      - {action: "NAVIGATE(laptop_1)", goal: [4.88, 3.38]}
      - {action: "PLACE(clock_1,near,laptop_1)", goal: [5.5, 4.465, 0.82]}
  - id: wi_026
    scene: kitchen_05
    text: "take the white cup from the island to the sink please"
    tags: [relation]
    note: "to the sink: near it, not in it"
    gold:
      - {action: "NAVIGATE(cup_1)", goal: [2.8, 3.68]}
      - {action: "PICK(cup_1)", goal: [2.8, 4.25, 0.965]}
      - {action: "NAVIGATE(sink_1)", goal: [4.0, 5.98]}
      - {action: "PLACE(cup_1,near,sink_1)", goal: [4.2, 6.7, 0.95]}
  - id: wi_027
    scene: living_room_01
    text: "go wait by the window"
    tags: [relation]
    gold:
      - {action: "NAVIGATE(window_1)", goal: [0.49, 2.64]}
  - id: wi_028
    scene: kitchen_04
    text: "the cup next to the microwave needs to go in the dishwasher"
    tags: [relation]
    gold:
      - {action: "NAVIGATE(cup_1)", goal: [1.02, 2.7]}
      - {action: "PICK(cup_1)", goal: [0.45, 2.7, 0.945]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [3.2, 1.02]}
      - {action: "OPEN(dishwasher_1)", goal: [3.1, 0.63, 0.51]}
      - {action: "PLACE(cup_1,in,dishwasher_1)", goal: [3.1, 0.35, 0.425]}
  - id: wi_029
    scene: bedroom_01
    text: "if the lamp next to the phone is off, turn it on"
    tags: [conditional, relation]
    note: "lamp_1 is off: the condition holds"
    gold:
      - {action: "NAVIGATE(lamp_1)", goal: [1.225, 3.63]}
      - {action: "TURN_ON(lamp_1)", goal: [1.3, 4.35, 0.97]}
  - id: wi_030
    scene: bedroom_04
    text: "if the tv's still on could you turn it off"
    tags: [conditional]
    note: "tv_1 is on: the condition holds"
    gold:
      - {action: "NAVIGATE(tv_1)", goal: [6.08, 2.75]}
      - {action: "TURN_OFF(tv_1)", goal: [6.73, 2.75, 1.4]}
  - id: wi_031
    scene: living_room_03
    text: "if the telly is on switch it off"
    tags: [conditional, unknown_synonym]
    note: "tv_1 is already off: the condition does not hold, nothing to do"
    gold: []
  - id: wi_032
    scene: kitchen_01
    text: "if the kettle's off, switch it on"
    tags: [conditional]
    note: "kettle_1 is off: the condition holds"
    gold:
      - {action: "NAVIGATE(kettle_1)", goal: [1.1, 1.02]}
      - {action: "TURN_ON(kettle_1)", goal: [1.1, 0.35, 1.14]}
  - id: wi_033
    scene: kitchen_03
    text: "if the oven is off turn it on, I want to bake"
    tags: [conditional]
    note: "oven_1 is already on: the condition does not hold"
    gold: []
  - id: wi_034
    scene: kitchen_04
    text: "close the fridge if it's open"
    tags: [conditional]
    note: "fridge_1 is open: the condition holds"
    gold:
      - {action: "NAVIGATE(fridge_1)", goal: [1.12, 3.967]}
      - {action: "CLOSE(fridge_1)", goal: [0.73, 4.1, 1.08]}
  - id: wi_035
    scene: kitchen_05
    text: "if the dishwasher is open, shut it"
    tags: [conditional]
    note: "dishwasher_1 is closed: the condition does not hold"
    gold: []
  - id: wi_036
    scene: living_room_05
    text: "turn the laptop on if it's off"
    tags: [conditional]
    note: "laptop_1 is off: the condition holds"
    gold:
      - {action: "NAVIGATE(laptop_1)", goal: [2.725, 2.72]}
      - {action: "TURN_ON(laptop_1)", goal: [2.75, 2.05, 0.46]}
  - id: wi_037
    scene: kitchen_06
    text: "if the microwave is running turn it off"
    tags: [conditional]
    note: "microwave_1 is on: the condition holds"
    gold:
      - {action: "NAVIGATE(microwave_1)", goal: [1.08, 2.98]}
      - {action: "TURN_OFF(microwave_1)", goal: [1.2, 3.605, 1.15]}
  - id: wi_038
    scene: bedroom_03
    text: "if the wardrobe is closed open it and put the blue toy inside"
    tags: [conditional]
    note: "wardrobe_1 is closed: the condition holds"
    gold:
      - {action: "NAVIGATE(wardrobe_1)", goal: [3.6, 2.98]}
      - {action: "OPEN(wardrobe_1)", goal: [3.6, 3.37, 1.2]}
      - {action: "NAVIGATE(toy_2)", goal: [2.32, 3.2]}
      - {action: "PICK(toy_2)", goal: [1.6, 3.2, 0.575]}
      - {action: "NAVIGATE(wardrobe_1)", goal: [3.6, 2.98]}
      - {action: "PLACE(toy_2,in,wardrobe_1)", goal: [3.6, 3.65, 1.0]}
  - id: wi_039
    scene: bedroom_05
    text: "if the reading lamp is already on leave it, otherwise switch it on"
    tags: [conditional]
    note: "the floor lamp by the armchair (lamp_2) is on: nothing to do"
    gold: []
  - id: wi_040
    scene: living_room_03
    text: "take all the pillows off the couch and put them on the coffee table"
    tags: [plural]
    gold:
      - {action: "NAVIGATE(pillow_1)", goal: [1.37, 1.9]}
      - {action: "PICK(pillow_1)", goal: [0.6, 1.9, 0.925]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [1.305, 2.6]}
      - {action: "PLACE(pillow_1,on,coffee_table_1)", goal: [1.985, 2.61, 0.5]}
      - {action: "NAVIGATE(pillow_2)", goal: [1.37, 3.267]}
      - {action: "PICK(pillow_2)", goal: [0.6, 3.3, 0.925]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [1.305, 2.6]}
      - {action: "PLACE(pillow_2,on,coffee_table_1)", goal: [1.985, 2.61, 0.5]}
  - id: wi_041
    scene: bedroom_02
    text: "put both pillows in the wardrobe"
    tags: [plural]
    gold:
      - {action: "NAVIGATE(pillow_1)", goal: [1.0, 2.08]}
      - {action: "PICK(pillow_1)", goal: [0.6, 2.75, 0.61]}
      - {action: "NAVIGATE(wardrobe_1)", goal: [4.2, 1.02]}
      - {action: "PLACE(pillow_1,in,wardrobe_1)", goal: [4.2, 0.35, 1.05]}
      - {action: "NAVIGATE(pillow_2)", goal: [1.0, 4.32]}
      - {action: "PICK(pillow_2)", goal: [0.6, 3.65, 0.61]}
      - {action: "NAVIGATE(wardrobe_1)", goal: [4.2, 1.02]}
      - {action: "PLACE(pillow_2,in,wardrobe_1)", goal: [4.2, 0.35, 1.05]}
  - id: wi_042
    scene: living_room_04
    text: "put the bowls and the plate from the dining table in the cabinet"
    tags: [plural]
    gold:
      - {action: "NAVIGATE(bowl_1)", goal: [5.28, 5.275]}
      - {action: "PICK(bowl_1)", goal: [5.9, 5.3, 0.8]}
      - {action: "NAVIGATE(cabinet_1)", goal: [7.08, 3.74]}
      - {action: "OPEN(cabinet_1)", goal: [7.47, 3.6, 0.51]}
      - {action: "PLACE(bowl_1,in,cabinet_1)", goal: [7.75, 3.6, 0.425]}
      - {action: "NAVIGATE(bowl_2)", goal: [5.28, 5.725]}
      - {action: "PICK(bowl_2)", goal: [5.95, 5.75, 0.8]}
      - {action: "NAVIGATE(cabinet_1)", goal: [7.08, 3.74]}
      - {action: "PLACE(bowl_2,in,cabinet_1)", goal: [7.75, 3.6, 0.425]}
      - {action: "NAVIGATE(plate_1)", goal: [6.82, 4.63]}
      - {action: "PICK(plate_1)", goal: [6.85, 5.35, 0.77]}
      - {action: "NAVIGATE(cabinet_1)", goal: [7.08, 3.74]}
      - {action: "PLACE(plate_1,in,cabinet_1)", goal: [7.75, 3.6, 0.425]}
  - id: wi_043
    scene: kitchen_02
    text: "load every mug into the dishwasher"
    tags: [plural]
    note: "every mug: the two on the counter and the black one on the cabinet"
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [5.5, 3.98]}
      - {action: "PICK(mug_1)", goal: [5.5, 4.55, 0.955]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [4.95, 3.98]}
      - {action: "PLACE(mug_1,in,dishwasher_1)", goal: [5.05, 4.65, 0.425]}
      - {action: "NAVIGATE(mug_2)", goal: [5.567, 3.98]}
      - {action: "PICK(mug_2)", goal: [5.8, 4.55, 0.955]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [4.95, 3.98]}
      - {action: "PLACE(mug_2,in,dishwasher_1)", goal: [5.05, 4.65, 0.425]}
      - {action: "NAVIGATE(mug_3)", goal: [4.98, 2.85]}
      - {action: "PICK(mug_3)", goal: [5.6, 2.85, 0.955]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [4.95, 3.98]}
      - {action: "PLACE(mug_3,in,dishwasher_1)", goal: [5.05, 4.65, 0.425]}
  - id: wi_044
    scene: kitchen_04
    text: "put both apples in the fridge"
    tags: [plural]
    gold:
      - {action: "NAVIGATE(apple_1)", goal: [2.43, 2.95]}
      - {action: "PICK(apple_1)", goal: [3.0, 2.95, 0.79]}
      - {action: "NAVIGATE(fridge_1)", goal: [1.12, 3.967]}
      - {action: "PLACE(apple_1,in,fridge_1)", goal: [0.45, 4.1, 0.9]}
      - {action: "NAVIGATE(apple_2)", goal: [3.075, 2.33]}
      - {action: "PICK(apple_2)", goal: [3.15, 2.95, 0.79]}
      - {action: "NAVIGATE(fridge_1)", goal: [1.12, 3.967]}
      - {action: "PLACE(apple_2,in,fridge_1)", goal: [0.45, 4.1, 0.9]}
  - id: wi_045
    scene: living_room_05
    text: "the toys on the sofa go on the bookshelf"
    tags: [plural]
    gold:
      - {action: "NAVIGATE(toy_1)", goal: [2.267, 1.37]}
      - {action: "PICK(toy_1)", goal: [2.2, 0.7, 0.9]}
      - {action: "NAVIGATE(bookshelf_1)", goal: [0.82, 3.2]}
      - {action: "PLACE(toy_1,on,bookshelf_1)", goal: [0.21, 3.21, 1.45]}
      - {action: "NAVIGATE(toy_2)", goal: [3.8, 1.37]}
      - {action: "PICK(toy_2)", goal: [3.8, 0.7, 0.9]}
      - {action: "NAVIGATE(bookshelf_1)", goal: [0.82, 3.2]}
      - {action: "PLACE(toy_2,on,bookshelf_1)", goal: [0.21, 3.21, 1.45]}
  - id: wi_046
    scene: kitchen_01
    text: "both mugs in the sink"
    tags: [plural, terse]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [1.92, 1.58]}
      - {action: "PICK(mug_1)", goal: [2.0, 2.15, 0.955]}
      - {action: "NAVIGATE(sink_1)", goal: [2.533, 1.02]}
      - {action: "PLACE(mug_1,in,sink_1)", goal: [2.4, 0.35, 0.45]}
      - {action: "NAVIGATE(mug_2)", goal: [2.24, 1.58]}
      - {action: "PICK(mug_2)", goal: [2.3, 2.15, 0.955]}
      - {action: "NAVIGATE(sink_1)", goal: [2.533, 1.02]}
      - {action: "PLACE(mug_2,in,sink_1)", goal: [2.4, 0.35, 0.45]}
  - id: wi_047
    scene: bedroom_04
    text: "turn off all the lamps"
    tags: [plural, conditional]
    note: "all the lamps: lamp_2 is already off, so only lamp_1"
    gold:
      - {action: "NAVIGATE(lamp_1)", goal: [0.87, 4.233]}
      - {action: "TURN_OFF(lamp_1)", goal: [0.13, 4.25, 1.02]}
  - id: wi_048
    scene: living_room_02
    text: "put the books from the bookshelf on the coffee table"
    tags: [plural]
    gold:
      - {action: "NAVIGATE(book_2)", goal: [5.32, 4.73]}
      - {action: "PICK(book_2)", goal: [5.4, 5.3, 1.02]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [3.26, 2.48]}
      - {action: "PLACE(book_2,on,coffee_table_1)", goal: [3.26, 3.21, 0.5]}
      - {action: "NAVIGATE(book_3)", goal: [5.8, 4.73]}
      - {action: "PICK(book_3)", goal: [5.8, 5.3, 1.02]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [3.26, 2.48]}
      - {action: "PLACE(book_3,on,coffee_table_1)", goal: [3.26, 3.21, 0.5]}
  - id: wi_049
    scene: kitchen_05
    text: "take the two boxes out of the tall cupboard and put them on the island"
    tags: [plural, unknown_synonym]
    gold:
      - {action: "NAVIGATE(box_1)", goal: [1.3, 5.98]}
      - {action: "OPEN(cabinet_1)", goal: [1.3, 6.37, 1.26]}
      - {action: "PICK(box_1)", goal: [1.1, 6.7, 1.15]}
      - {action: "NAVIGATE(kitchen_island_1)", goal: [4.92, 4.6]}
      - {action: "PLACE(box_1,on,kitchen_island_1)", goal: [4.16, 4.61, 1.0]}
      - {action: "NAVIGATE(box_2)", goal: [1.5, 5.98]}
      - {action: "PICK(box_2)", goal: [1.5, 6.7, 1.15]}
      - {action: "NAVIGATE(kitchen_island_1)", goal: [4.92, 4.6]}
      - {action: "PLACE(box_2,on,kitchen_island_1)", goal: [4.16, 4.61, 1.0]}
  - id: wi_050
    scene: kitchen_05
    text: "microwave the orange bowl"
    tags: [noun_as_verb]
    note: "microwave X: in the microwave, door shut, switched on"
    gold:
      - {action: "NAVIGATE(bowl_1)", goal: [7.1, 5.98]}
      - {action: "PICK(bowl_1)", goal: [7.1, 6.55, 0.935]}
      - {action: "NAVIGATE(microwave_1)", goal: [7.6, 5.98]}
      - {action: "OPEN(microwave_1)", goal: [7.6, 6.595, 1.08]}
      - {action: "PLACE(bowl_1,in,microwave_1)", goal: [7.6, 6.8, 1.05]}
      - {action: "CLOSE(microwave_1)", goal: [7.6, 6.595, 1.08]}
      - {action: "TURN_ON(microwave_1)", goal: [7.6, 6.605, 1.15]}
  - id: wi_051
    scene: kitchen_01
    text: "bin the banana"
    tags: [noun_as_verb, terse]
    gold:
      - {action: "NAVIGATE(banana_1)", goal: [1.9, 3.22]}
      - {action: "PICK(banana_1)", goal: [1.9, 2.65, 0.925]}
      - {action: "NAVIGATE(trash_can_1)", goal: [0.895, 3.7]}
      - {action: "PLACE(banana_1,in,trash_can_1)", goal: [0.3, 3.7, 0.3]}
  - id: wi_052
    scene: living_room_04
    text: "shelve the orange magazine"
    tags: [noun_as_verb]
    gold:
      - {action: "NAVIGATE(magazine_1)", goal: [4.217, 1.07]}
      - {action: "PICK(magazine_1)", goal: [4.3, 0.45, 0.555]}
      - {action: "NAVIGATE(bookshelf_1)", goal: [1.49, 0.82]}
      - {action: "PLACE(magazine_1,on,bookshelf_1)", goal: [1.49, 0.06, 1.18]}
  - id: wi_053
    scene: kitchen_02
    text: "fridge the green apple pls"
    tags: [noun_as_verb]
    gold:
      - {action: "NAVIGATE(apple_1)", goal: [3.62, 1.733]}
      - {action: "PICK(apple_1)", goal: [3.0, 1.8, 0.79]}
      - {action: "NAVIGATE(fridge_1)", goal: [0.4, 3.88]}
      - {action: "OPEN(fridge_1)", goal: [0.4, 4.27, 1.08]}
      - {action: "PLACE(apple_1,in,fridge_1)", goal: [0.4, 4.55, 0.9]}
  - id: wi_054
    scene: living_room_02
    text: "water the plant with the glass from the side table"
    tags: [noun_as_verb]
    note: "water: POUR into the plant"
    gold:
      - {action: "NAVIGATE(glass_1)", goal: [5.35, 1.22]}
      - {action: "PICK(glass_1)", goal: [5.35, 0.65, 0.61]}
      - {action: "NAVIGATE(plant_1)", goal: [1.045, 5.025]}
      - {action: "POUR(glass_1,plant_1)", goal: [0.4, 5.1, 1.25]}
  - id: wi_055
    scene: kitchen_02
    text: "boil the kettle"
    tags: [noun_as_verb]
    note: "the domain has no boiling: switching the kettle on boils it"
    gold:
      - {action: "NAVIGATE(kettle_1)", goal: [1.05, 3.98]}
      - {action: "TURN_ON(kettle_1)", goal: [1.05, 4.6, 1.14]}
  - id: wi_056
    scene: kitchen_06
    text: "brew some coffee"
    tags: [noun_as_verb]
    note: "brew coffee: switch the coffee maker on"
    gold:
      - {action: "NAVIGATE(coffee_maker_1)", goal: [4.67, 2.98]}
      - {action: "TURN_ON(coffee_maker_1)", goal: [4.7, 3.655, 1.2]}
  - id: wi_057
    scene: kitchen_04
    text: "put the kettle on"
    tags: [noun_as_verb]
    note: "British: switch the kettle on (no landmark to place it on)"
    gold:
      - {action: "NAVIGATE(kettle_1)", goal: [1.02, 0.475]}
      - {action: "TURN_ON(kettle_1)", goal: [0.35, 0.25, 1.14]}
  - id: wi_058
    scene: kitchen_03
    text: "trash the red magazine"
    tags: [noun_as_verb]
    gold:
      - {action: "NAVIGATE(magazine_1)", goal: [2.32, 4.85]}
      - {action: "PICK(magazine_1)", goal: [1.6, 4.85, 0.755]}
      - {action: "NAVIGATE(trash_can_1)", goal: [6.7, 0.895]}
      - {action: "PLACE(magazine_1,in,trash_can_1)", goal: [6.7, 0.3, 0.3]}
  - id: wi_059
    scene: bedroom_04
    text: "cover the bed with the red blanket"
    tags: [noun_as_verb]
    gold:
      - {action: "NAVIGATE(blanket_1)", goal: [4.333, 4.48]}
      - {action: "PICK(blanket_1)", goal: [4.4, 5.2, 1.075]}
      - {action: "NAVIGATE(bed_1)", goal: [2.52, 2.75]}
      - {action: "PLACE(blanket_1,on,bed_1)", goal: [1.76, 2.76, 0.68]}
  - id: wi_060
    scene: living_room_05
    text: "the white cup, not the green mug, goes on the side table with the glass"
    tags: [negation]
    gold:
      - {action: "NAVIGATE(cup_1)", goal: [3.97, 2.1]}
      - {action: "PICK(cup_1)", goal: [3.35, 2.1, 0.465]}
      - {action: "NAVIGATE(side_table_2)", goal: [4.435, 0.995]}
      - {action: "PLACE(cup_1,on,side_table_2)", goal: [4.435, 0.285, 0.68]}
  - id: wi_061
    scene: kitchen_01
    text: "put the white bowl in the sink, not the green one"
    tags: [negation]
    gold:
      - {action: "NAVIGATE(bowl_2)", goal: [3.98, 2.75]}
      - {action: "PICK(bowl_2)", goal: [4.6, 2.75, 0.935]}
      - {action: "NAVIGATE(sink_1)", goal: [2.533, 1.02]}
      - {action: "PLACE(bowl_2,in,sink_1)", goal: [2.4, 0.35, 0.45]}
  - id: wi_062
    scene: bedroom_04
    text: "turn on the lamp that isn't on"
    tags: [negation]
    gold:
      - {action: "NAVIGATE(lamp_2)", goal: [0.87, 1.25]}
      - {action: "TURN_ON(lamp_2)", goal: [0.13, 1.25, 1.02]}
  - id: wi_063
    scene: living_room_02
    text: "grab the mug that's not red and put it on the side table"
    tags: [negation]
    gold:
      - {action: "NAVIGATE(mug_2)", goal: [4.02, 3.3]}
      - {action: "PICK(mug_2)", goal: [3.3, 3.35, 0.475]}
      - {action: "NAVIGATE(side_table_1)", goal: [5.4, 1.22]}
      - {action: "PLACE(mug_2,on,side_table_1)", goal: [5.51, 0.51, 0.63]}
  - id: wi_064
    scene: kitchen_05
    text: "put the white mug in the dishwasher. not the black one!"
    tags: [negation]
    gold:
      - {action: "NAVIGATE(mug_2)", goal: [2.36, 5.98]}
      - {action: "PICK(mug_2)", goal: [2.5, 6.55, 0.955]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [4.2, 5.98]}
      - {action: "OPEN(dishwasher_1)", goal: [4.3, 6.37, 0.51]}
      - {action: "PLACE(mug_2,in,dishwasher_1)", goal: [4.3, 6.65, 0.425]}
  - id: wi_065
    scene: bedroom_01
    text: "open the wardrobe but don't take anything out of it"
    tags: [negation]
    gold:
      - {action: "NAVIGATE(wardrobe_1)", goal: [3.98, 1.2]}
      - {action: "OPEN(wardrobe_1)", goal: [4.37, 1.2, 1.2]}
  - id: wi_066
    scene: living_room_04
    text: "move the red book, not the blue one, onto the side table"
    tags: [negation]
    gold:
      - {action: "NAVIGATE(book_1)", goal: [1.1, 0.82]}
      - {action: "PICK(book_1)", goal: [1.1, 0.25, 1.12]}
      - {action: "NAVIGATE(side_table_1)", goal: [4.31, 1.07]}
      - {action: "PLACE(book_1,on,side_table_1)", goal: [4.31, 0.26, 0.63]}
  - id: wi_067
    scene: kitchen_06
    text: "put the cup that isn't yellow in the dishwasher"
    tags: [negation]
    gold:
      - {action: "NAVIGATE(cup_1)", goal: [3.2, 1.02]}
      - {action: "PICK(cup_1)", goal: [3.2, 0.45, 0.945]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [2.4, 1.02]}
      - {action: "PLACE(cup_1,in,dishwasher_1)", goal: [2.3, 0.35, 0.425]}
  - id: wi_068
    scene: bedroom_02
    text: "leave the white pillow where it is, just put the blue one on the armchair"
    tags: [negation]
    gold:
      - {action: "NAVIGATE(pillow_2)", goal: [1.0, 4.32]}
      - {action: "PICK(pillow_2)", goal: [0.6, 3.65, 0.61]}
      - {action: "NAVIGATE(armchair_1)", goal: [0.867, 1.32]}
      - {action: "PLACE(pillow_2,on,armchair_1)", goal: [0.99, 0.56, 0.98]}
  - id: wi_069
    scene: kitchen_06
    text: "the bowl's already in the microwave, put the yellow cup in there too"
    tags: [landmark_less]
    note: "in there: the microwave"
    gold:
      - {action: "NAVIGATE(cup_2)", goal: [4.88, 1.65]}
      - {action: "PICK(cup_2)", goal: [5.45, 1.65, 0.945]}
      - {action: "NAVIGATE(microwave_1)", goal: [1.08, 2.98]}
      - {action: "OPEN(microwave_1)", goal: [1.2, 3.595, 1.08]}
      - {action: "PLACE(cup_2,in,microwave_1)", goal: [1.2, 3.8, 1.05]}
  - id: wi_070
    scene: bedroom_05
    text: "pick up the keys and drop them inside"
    tags: [landmark_less]
    note: "inside: the one box, on the dresser with the keys"
    gold:
      - {action: "NAVIGATE(keys_1)", goal: [1.74, 0.92]}
      - {action: "PICK(keys_1)", goal: [1.7, 0.35, 0.86]}
      - {action: "NAVIGATE(box_1)", goal: [1.2, 0.92]}
      - {action: "PLACE(keys_1,in,box_1)", goal: [1.2, 0.3, 0.925]}
  - id: wi_071
    scene: living_room_01
    text: "put the remote inside"
    tags: [landmark_less]
    note: "no container in the room: nothing to put it in"
    gold: []
  - id: wi_072
    scene: living_room_04
    text: "the blue vase goes inside"
    tags: [landmark_less]
    note: "inside: the cabinet it stands on"
    gold:
      - {action: "NAVIGATE(vase_1)", goal: [7.08, 3.2]}
      - {action: "PICK(vase_1)", goal: [7.65, 3.2, 1.0]}
      - {action: "NAVIGATE(cabinet_1)", goal: [7.08, 3.74]}
      - {action: "OPEN(cabinet_1)", goal: [7.47, 3.6, 0.51]}
      - {action: "PLACE(vase_1,in,cabinet_1)", goal: [7.75, 3.6, 0.425]}
  - id: wi_073
    scene: bedroom_03
    text: "put the blue toy away inside"
    tags: [landmark_less]
    note: "inside: the wardrobe (the other container is the bin)"
    gold:
      - {action: "NAVIGATE(toy_2)", goal: [2.32, 3.2]}
      - {action: "PICK(toy_2)", goal: [1.6, 3.2, 0.575]}
      - {action: "NAVIGATE(wardrobe_1)", goal: [3.6, 2.98]}
      - {action: "OPEN(wardrobe_1)", goal: [3.6, 3.37, 1.2]}
      - {action: "PLACE(toy_2,in,wardrobe_1)", goal: [3.6, 3.65, 1.0]}
  - id: wi_074
    scene: living_room_03
    text: "pop the phone inside"
    tags: [landmark_less]
    note: "the only container is the trash can: not an obvious place for a phone"
    gold: []
  - id: wi_075
    scene: kitchen_03
    text: "the brown bottle should be cold, put it in"
    tags: [landmark_less]
    note: "in: the fridge (cold)"
    gold:
      - {action: "NAVIGATE(bottle_1)", goal: [5.98, 2.117]}
      - {action: "PICK(bottle_1)", goal: [6.6, 2.0, 1.04]}
      - {action: "NAVIGATE(fridge_1)", goal: [3.45, 4.88]}
      - {action: "OPEN(fridge_1)", goal: [3.45, 5.27, 1.08]}
      - {action: "PLACE(bottle_1,in,fridge_1)", goal: [3.45, 5.55, 0.9]}
  - id: wi_076
    scene: kitchen_01
    text: "set the red mug next to the kettle"
    tags: [verb_as_noun, relation]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [1.92, 1.58]}
      - {action: "PICK(mug_1)", goal: [2.0, 2.15, 0.955]}
      - {action: "NAVIGATE(kettle_1)", goal: [1.1, 1.02]}
      - {action: "PLACE(mug_1,near,kettle_1)", goal: [1.1, 0.625, 1.17]}
  - id: wi_077
    scene: living_room_01
    text: "walk the remote over to the armchair"
    tags: [verb_as_noun]
    gold:
      - {action: "NAVIGATE(remote_1)", goal: [2.47, 1.75]}
      - {action: "PICK(remote_1)", goal: [1.7, 1.75, 0.865]}
      - {action: "NAVIGATE(armchair_1)", goal: [0.463, 1.358]}
      - {action: "PLACE(remote_1,on,armchair_1)", goal: [1.071, 0.749, 0.98]}
  - id: wi_078
    scene: kitchen_04
    text: "make sure the fridge is closed"
    tags: [verb_as_noun, conditional]
    note: "fridge_1 is open"
    gold:
      - {action: "NAVIGATE(fridge_1)", goal: [1.12, 3.967]}
      - {action: "CLOSE(fridge_1)", goal: [0.73, 4.1, 1.08]}
  - id: wi_079
    scene: living_room_05
    text: "make sure the tv is off"
    tags: [verb_as_noun, conditional]
    note: "tv_1 is already off"
    gold: []
  - id: wi_080
    scene: bedroom_05
    text: "light the small white lamp"
    tags: [verb_as_noun]
    gold:
      - {action: "NAVIGATE(lamp_1)", goal: [0.875, 3.63]}
      - {action: "TURN_ON(lamp_1)", goal: [0.95, 4.35, 0.97]}
  - id: wi_081
    scene: bedroom_04
    text: "park yourself by the dresser"
    tags: [verb_as_noun]
    gold:
      - {action: "NAVIGATE(dresser_1)", goal: [6.08, 2.75]}
  - id: wi_082
    scene: living_room_02
    text: "stand the purple vase on the side table"
    tags: [verb_as_noun]
    note: "stand: a verb here, not the tv stand"
    gold:
      - {action: "NAVIGATE(vase_1)", goal: [6.25, 4.73]}
      - {action: "PICK(vase_1)", goal: [6.25, 5.32, 1.125]}
      - {action: "NAVIGATE(side_table_1)", goal: [5.4, 1.22]}
      - {action: "PLACE(vase_1,on,side_table_1)", goal: [5.51, 0.51, 0.63]}
  - id: wi_083
    scene: bedroom_03
    text: "hiya! when you've got a minute could you pop the purple book from the nightstand back on the bookshelf, she keeps losing it"
    tags: [chatty]
    gold:
      - {action: "NAVIGATE(book_1)", goal: [0.87, 2.525]}
      - {action: "PICK(book_1)", goal: [0.33, 2.55, 0.515]}
      - {action: "NAVIGATE(bookshelf_1)", goal: [3.68, 2.0]}
      - {action: "PLACE(book_1,on,bookshelf_1)", goal: [4.29, 1.99, 1.08]}
  - id: wi_084
    scene: kitchen_02
    text: "ok so the milk's in the fridge right? I'd love some in the yellow cup if that's not too much trouble"
    tags: [chatty]
    gold:
      - {action: "NAVIGATE(milk_1)", goal: [0.4, 3.88]}
      - {action: "OPEN(fridge_1)", goal: [0.4, 4.27, 1.08]}
      - {action: "PICK(milk_1)", goal: [0.4, 4.55, 1.125]}
      - {action: "NAVIGATE(cup_1)", goal: [2.92, 2.42]}
      - {action: "POUR(milk_1,cup_1)", goal: [2.5, 1.85, 0.99]}
  - id: wi_085
    scene: living_room_04
    text: "morning! could you be a dear and put the grey lamp on as well, it's a bit gloomy over here"
    tags: [chatty]
    gold:
      - {action: "NAVIGATE(lamp_2)", goal: [0.945, 3.35]}
      - {action: "TURN_ON(lamp_2)", goal: [0.35, 3.35, 1.45]}
  - id: wi_086
    scene: bedroom_02
    text: "so sorry to bother you, but the white mug on my desk is empty, could you move it onto the dresser for now?"
    tags: [chatty]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [4.88, 3.4]}
      - {action: "PICK(mug_1)", goal: [5.45, 3.4, 0.805]}
      - {action: "NAVIGATE(dresser_1)", goal: [3.1, 4.08]}
      - {action: "PLACE(mug_1,on,dresser_1)", goal: [3.41, 4.74, 0.93]}
  - id: wi_087
    scene: kitchen_05
    text: "hey there, I'm going to start cooking in a bit, would you mind turning the oven on for me? thanks a million"
    tags: [chatty]
    gold:
      - {action: "NAVIGATE(oven_1)", goal: [6.45, 5.98]}
      - {action: "TURN_ON(oven_1)", goal: [6.55, 6.38, 0.85]}
  - id: wi_088
    scene: living_room_01
    text: "ugh it's pitch black in here and I'm trying to watch my show, can you get the lamp on"
    tags: [chatty]
    gold:
      - {action: "NAVIGATE(lamp_1)", goal: [0.895, 4.3]}
      - {action: "TURN_ON(lamp_1)", goal: [0.3, 4.3, 1.45]}
  - id: wi_089
    scene: bedroom_04
    text: "honestly that glass on the side table has been there for days lol, could you stick it on the dresser"
    tags: [chatty]
    gold:
      - {action: "NAVIGATE(glass_1)", goal: [6.283, 1.02]}
      - {action: "PICK(glass_1)", goal: [6.05, 0.45, 0.61]}
      - {action: "NAVIGATE(dresser_1)", goal: [6.08, 2.27]}
      - {action: "PLACE(glass_1,on,dresser_1)", goal: [6.64, 2.74, 0.88]}
  - id: wi_090
    scene: kitchen_06
    text: "Hi robot :) the blue mug on the counter is dirty, could you load it into the dishwasher for me? cheers"
    tags: [chatty]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [3.0, 1.02]}
      - {action: "PICK(mug_1)", goal: [3.0, 0.45, 0.955]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [2.4, 1.02]}
      - {action: "PLACE(mug_1,in,dishwasher_1)", goal: [2.3, 0.35, 0.425]}
  - id: wi_091
    scene: living_room_03
    text: "lamp off"
    tags: [terse]
    gold:
      - {action: "NAVIGATE(lamp_1)", goal: [0.895, 4.1]}
      - {action: "TURN_OFF(lamp_1)", goal: [0.3, 4.1, 1.45]}
  - id: wi_092
    scene: living_room_05
    text: "telly on"
    tags: [terse, unknown_synonym]
    gold:
      - {action: "NAVIGATE(tv_1)", goal: [3.0, 4.13]}
      - {action: "TURN_ON(tv_1)", goal: [3.0, 4.76, 1.15]}
  - id: wi_093
    scene: living_room_02
    text: "remote -> couch"
    tags: [terse]
    gold:
      - {action: "NAVIGATE(remote_1)", goal: [4.02, 3.1]}
      - {action: "PICK(remote_1)", goal: [3.45, 3.1, 0.435]}
      - {action: "NAVIGATE(sofa_1)", goal: [3.171, 2.445]}
      - {action: "PLACE(remote_1,on,sofa_1)", goal: [2.99, 1.685, 0.93]}
  - id: wi_094
    scene: kitchen_03
    text: "kettle off"
    tags: [terse]
    gold:
      - {action: "NAVIGATE(kettle_1)", goal: [5.98, 2.4]}
      - {action: "TURN_OFF(kettle_1)", goal: [6.6, 2.4, 1.14]}
  - id: wi_095
    scene: kitchen_06
    text: "bin."
    tags: [terse]
    gold:
      - {action: "NAVIGATE(trash_can_1)", goal: [5.3, 0.895]}
  - id: wi_096
    scene: bedroom_05
    text: "phone to dresser"
    tags: [terse]
    gold:
      - {action: "NAVIGATE(phone_1)", goal: [0.875, 3.63]}
      - {action: "PICK(phone_1)", goal: [0.95, 4.14, 0.555]}
      - {action: "NAVIGATE(dresser_1)", goal: [1.59, 0.92]}
      - {action: "PLACE(phone_1,on,dresser_1)", goal: [1.59, 0.26, 0.93]}
  - id: wi_097
    scene: kitchen_04
    text: "microwave shut"
    tags: [terse]
    gold:
      - {action: "NAVIGATE(microwave_1)", goal: [1.02, 3.35]}
      - {action: "CLOSE(microwave_1)", goal: [0.425, 3.35, 1.08]}
  - id: wi_098
    scene: bedroom_05
    text: "wardrobe open"
    tags: [terse]
    gold:
      - {action: "NAVIGATE(wardrobe_1)", goal: [1.02, 1.35]}
      - {action: "OPEN(wardrobe_1)", goal: [0.63, 1.5, 1.2]}
  - id: wi_099
    scene: living_room_01
    text: "can you feed the dog, his bowl is by the door"
    tags: [out_of_vocabulary]
    note: "no dog, no bowl, no door in this room"
    gold: []
  - id: wi_100
    scene: kitchen_01
    text: "make me a sandwich"
    tags: [out_of_vocabulary]
    note: "no bread and no making action"
    gold: []
  - id: wi_101
    scene: bedroom_01
    text: "open the window a crack, it's stuffy in here"
    tags: [out_of_vocabulary]
    note: "the window cannot be opened in this domain"
    gold: []
  - id: wi_102
    scene: living_room_03
    text: "vacuum under the couch"
    tags: [out_of_vocabulary]
    note: "no vacuuming action"
    gold: []
  - id: wi_103
    scene: kitchen_03
    text: "put the eggs in the fridge"
    tags: [out_of_vocabulary]
    note: "no eggs in the scene"
    gold: []
  - id: wi_104
    scene: bedroom_04
    text: "fold the laundry that's on the bed"
    tags: [out_of_vocabulary]
    note: "no laundry, no folding action"
    gold: []
  - id: wi_105
    scene: living_room_04
    text: "close the door behind you"
    tags: [out_of_vocabulary]
    note: "the door cannot be closed in this domain"
    gold: []
  - id: wi_106
    scene: kitchen_02
    text: "mop the floor by the fridge"
    tags: [out_of_vocabulary]
    note: "no mopping action"
    gold: []
  - id: wi_107
    scene: bedroom_02
    text: "plug my phone in to charge"
    tags: [out_of_vocabulary]
    note: "no charger, no plugging action"
    gold: []
  - id: wi_108
    scene: living_room_05
    text: "put the toys in the toy box"
    tags: [out_of_vocabulary]
    note: "no box in this room"
    gold: []
  - id: wi_109
    scene: kitchen_05
    text: "start the dishwasher"
    tags: [out_of_vocabulary]
    note: "the dishwasher has no switch in this domain"
    gold: []
  - id: wi_110
    scene: bedroom_03
    text: "turn on the ceiling fan"
    tags: [out_of_vocabulary]
    note: "no fan"
    gold: []
  - id: wi_111
    scene: kitchen_06
    text: "water the plant with the watering can"
    tags: [out_of_vocabulary, noun_as_verb]
    note: "no watering can in the scene"
    gold: []
  - id: wi_112
    scene: living_room_02
    text: "bring me the newspaper"
    tags: [out_of_vocabulary]
    note: "no newspaper (the magazine is not one)"
    gold: []
  - id: wi_113
    scene: bedroom_05
    text: "put the banana on the nightstand"
    tags: [out_of_vocabulary]
    note: "no banana in this bedroom"
    gold: []
  - id: wi_114
    scene: kitchen_04
    text: "put the forks away in the drawer"
    tags: [out_of_vocabulary]
    note: "no forks, no drawer"
    gold: []
  - id: wi_115
    scene: bedroom_02
    text: "grab the green pillow off the bed"
    tags: [out_of_vocabulary]
    note: "the pillows are white and blue: no green one"
    gold: []
  - id: wi_116
    scene: living_room_04
    text: "dim the lamp by the sofa a little"
    tags: [out_of_vocabulary]
    note: "no dimming action"
    gold: []
