# test.yaml: gold goals annotated by tools/annotate_goals.py; this file is the source of truth.
split: test
instructions:
  - id: te_001
    scene: kitchen_05
    text: "put the black mug into the dishwasher and the white one beside the sink"
    tags: [attribute, missing_step, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [2.3, 5.98]}
      - {action: "PICK(mug_1)", goal: [2.3, 6.55, 0.955]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [4.2, 5.98]}
      - {action: "OPEN(dishwasher_1)", goal: [4.3, 6.37, 0.51]}
      - {action: "PLACE(mug_1,in,dishwasher_1)", goal: [4.3, 6.65, 0.425]}
      - {action: "NAVIGATE(mug_2)", goal: [2.36, 5.98]}
      - {action: "PICK(mug_2)", goal: [2.5, 6.55, 0.955]}
      - {action: "NAVIGATE(sink_1)", goal: [4.0, 5.98]}
      - {action: "PLACE(mug_2,near,sink_1)", goal: [4.2, 6.7, 0.95]}
  - id: te_002
    scene: kitchen_06
    text: "there's an apple in the fridge, could it go on the breakfast bar?"
    tags: [missing_step, synonym, paraphrase, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(apple_1)", goal: [0.4, 2.88]}
      - {action: "OPEN(fridge_1)", goal: [0.4, 3.27, 1.08]}
      - {action: "PICK(apple_1)", goal: [0.42, 3.45, 1.19]}
      - {action: "NAVIGATE(kitchen_island_1)", goal: [4.88, 2.0]}
      - {action: "PLACE(apple_1,on,kitchen_island_1)", goal: [5.61, 2.01, 0.98]}
  - id: te_003
    scene: kitchen_01
    text: "chuck the banana in the garbage, then return the bowl on the cabinet to the island"
    tags: [synonym, spatial_relation, sequencing, multi_step]
    gold:
      - {action: "NAVIGATE(banana_1)", goal: [1.9, 3.22]}
      - {action: "PICK(banana_1)", goal: [1.9, 2.65, 0.925]}
      - {action: "NAVIGATE(trash_can_1)", goal: [0.895, 3.7]}
      - {action: "PLACE(banana_1,in,trash_can_1)", goal: [0.3, 3.7, 0.3]}
      - {action: "NAVIGATE(bowl_2)", goal: [3.98, 2.75]}
      - {action: "PICK(bowl_2)", goal: [4.6, 2.75, 0.935]}
      - {action: "NAVIGATE(kitchen_island_1)", goal: [3.62, 2.533]}
      - {action: "PLACE(bowl_2,on,kitchen_island_1)", goal: [2.86, 2.41, 0.98]}
  - id: te_004
    scene: kitchen_01
    text: "Could you stick the red mug in the basin?"
    tags: [attribute, synonym, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [1.92, 1.58]}
      - {action: "PICK(mug_1)", goal: [2.0, 2.15, 0.955]}
      - {action: "NAVIGATE(sink_1)", goal: [2.533, 1.02]}
      - {action: "PLACE(mug_1,in,sink_1)", goal: [2.4, 0.35, 0.45]}
  - id: te_005
    scene: living_room_02
    text: "can ya stick the green book from the bookcase on the coffee table"
    tags: [attribute, synonym, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(book_2)", goal: [5.32, 4.73]}
      - {action: "PICK(book_2)", goal: [5.4, 5.3, 1.02]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [3.26, 2.48]}
      - {action: "PLACE(book_2,on,coffee_table_1)", goal: [3.26, 3.21, 0.5]}
  - id: te_006
    scene: kitchen_06
    text: "fill the yellow cup with milk"
    tags: [attribute, missing_step, paraphrase, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(milk_1)", goal: [0.4, 2.88]}
      - {action: "OPEN(fridge_1)", goal: [0.4, 3.27, 1.08]}
      - {action: "PICK(milk_1)", goal: [0.25, 3.6, 1.025]}
      - {action: "NAVIGATE(cup_2)", goal: [4.88, 1.65]}
      - {action: "POUR(milk_1,cup_2)", goal: [5.45, 1.65, 1.14]}
  - id: te_007
    scene: bedroom_03
    text: "pop the red toy from the shelf into the wardrobe"
    tags: [attribute, spatial_relation, missing_step, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(toy_1)", goal: [3.68, 2.25]}
      - {action: "PICK(toy_1)", goal: [4.25, 2.25, 1.05]}
      - {action: "NAVIGATE(wardrobe_1)", goal: [3.6, 2.98]}
      - {action: "OPEN(wardrobe_1)", goal: [3.6, 3.37, 1.2]}
      - {action: "PLACE(toy_1,in,wardrobe_1)", goal: [3.6, 3.65, 1.0]}
  - id: te_008
    scene: bedroom_05
    text: "grab the tumbler off the nightstand and put it down beside the vase"
    tags: [synonym, multi_step]
    gold:
      - {action: "NAVIGATE(glass_1)", goal: [3.325, 3.63]}
      - {action: "PICK(glass_1)", goal: [3.5, 4.15, 0.61]}
      - {action: "NAVIGATE(vase_1)", goal: [2.05, 0.92]}
      - {action: "PLACE(glass_1,near,vase_1)", goal: [2.05, 0.56, 1.15]}
  - id: te_009
    scene: living_room_01
    text: "tidy up the coffee table - cup and mug both over to the little side table"
    tags: [paraphrase, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(cup_1)", goal: [2.9, 3.52]}
      - {action: "PICK(cup_1)", goal: [2.9, 2.85, 0.495]}
      - {action: "NAVIGATE(side_table_1)", goal: [2.27, 3.96]}
      - {action: "PLACE(cup_1,on,side_table_1)", goal: [1.61, 3.96, 0.63]}
      - {action: "NAVIGATE(mug_1)", goal: [2.9, 1.48]}
      - {action: "PICK(mug_1)", goal: [3.0, 2.2, 0.505]}
      - {action: "NAVIGATE(side_table_1)", goal: [2.27, 3.96]}
      - {action: "PLACE(mug_1,on,side_table_1)", goal: [1.61, 3.96, 0.63]}
  - id: te_010
    scene: living_room_05
    text: "swing by the settee"
    tags: [navigation, synonym]
    gold:
      - {action: "NAVIGATE(sofa_1)", goal: [3.0, 1.37]}
  - id: te_011
    scene: kitchen_06
    text: "the bowl in the microwave's done, pop it on the worktop by the fridge"
    tags: [missing_step, synonym, spatial_relation, paraphrase, multi_step]
    gold:
      - {action: "NAVIGATE(bowl_1)", goal: [1.08, 2.98]}
      - {action: "OPEN(microwave_1)", goal: [1.2, 3.595, 1.08]}
      - {action: "PICK(bowl_1)", goal: [1.2, 3.8, 0.955]}
      - {action: "NAVIGATE(counter_3)", goal: [1.51, 2.98]}
      - {action: "PLACE(bowl_1,on,counter_3)", goal: [1.51, 3.69, 0.98]}
  - id: te_012
    scene: kitchen_06
    text: "hop over to the basin pls"
    tags: [navigation, synonym, chatty]
    gold:
      - {action: "NAVIGATE(sink_1)", goal: [1.733, 1.02]}
  - id: te_013
    scene: living_room_05
    text: "flip on the black lamp, then pop the blue toy onto the coffee table"
    tags: [attribute, synonym, sequencing, multi_step]
    gold:
      - {action: "NAVIGATE(lamp_2)", goal: [5.245, 0.392]}
      - {action: "TURN_ON(lamp_2)", goal: [4.65, 0.2, 1.12]}
      - {action: "NAVIGATE(toy_2)", goal: [3.8, 1.37]}
      - {action: "PICK(toy_2)", goal: [3.8, 0.7, 0.9]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [3.21, 1.28]}
      - {action: "PLACE(toy_2,on,coffee_table_1)", goal: [3.21, 1.96, 0.5]}
  - id: te_014
    scene: living_room_05
    text: "would you mind grabbing the green mug and the cup from the coffee table and sticking them on the side table beside the glass?"
    tags: [spatial_relation, synonym, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [3.275, 2.72]}
      - {action: "PICK(mug_1)", goal: [3.15, 2.1, 0.475]}
      - {action: "NAVIGATE(side_table_2)", goal: [4.435, 0.995]}
      - {action: "PLACE(mug_1,on,side_table_2)", goal: [4.435, 0.285, 0.68]}
      - {action: "NAVIGATE(cup_1)", goal: [3.97, 2.1]}
      - {action: "PICK(cup_1)", goal: [3.35, 2.1, 0.465]}
      - {action: "NAVIGATE(side_table_2)", goal: [4.435, 0.995]}
      - {action: "PLACE(cup_1,on,side_table_2)", goal: [4.435, 0.285, 0.68]}
  - id: te_015
    scene: bedroom_05
    text: "make your way over to the closet"
    tags: [navigation, synonym, paraphrase]
    gold:
      - {action: "NAVIGATE(wardrobe_1)", goal: [1.02, 1.35]}
  - id: te_016
    scene: bedroom_01
    text: "please position yourself by the dresser"
    tags: [navigation, paraphrase, chatty]
    gold:
      - {action: "NAVIGATE(dresser_1)", goal: [0.92, 1.3]}
  - id: te_017
    scene: living_room_05
    text: "switch the telly on, and bring the remote over to the couch after"
    tags: [synonym, sequencing, multi_step]
    gold:
      - {action: "NAVIGATE(tv_1)", goal: [3.0, 4.13]}
      - {action: "TURN_ON(tv_1)", goal: [3.0, 4.76, 1.15]}
      - {action: "NAVIGATE(remote_1)", goal: [3.2, 1.28]}
      - {action: "PICK(remote_1)", goal: [3.2, 1.85, 0.435]}
      - {action: "NAVIGATE(sofa_1)", goal: [3.367, 1.37]}
      - {action: "PLACE(remote_1,on,sofa_1)", goal: [2.99, 0.41, 0.93]}
  - id: te_018
    scene: living_room_01
    text: "hang around by the bookcase"
    tags: [navigation, synonym]
    gold:
      - {action: "NAVIGATE(bookshelf_1)", goal: [3.34, 4.16]}
  - id: te_019
    scene: kitchen_02
    text: "kill the coffee maker. after that, grab the blue bowl out of the cupboard and set it down beside the glass"
    tags: [attribute, synonym, sequencing, multi_step]
    gold:
      - {action: "NAVIGATE(coffee_maker_1)", goal: [4.98, 3.2]}
      - {action: "TURN_OFF(coffee_maker_1)", goal: [5.605, 3.2, 1.2]}
      - {action: "PICK(bowl_2)", goal: [5.7, 2.9, 0.485]}
      - {action: "NAVIGATE(glass_1)", goal: [2.92, 2.42]}
      - {action: "PLACE(bowl_2,near,glass_1)", goal: [2.3, 2.09, 0.92]}
  - id: te_020
    scene: living_room_02
    text: "I'd like the red mug over on the side table"
    tags: [attribute, paraphrase, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [1.98, 3.3]}
      - {action: "PICK(mug_1)", goal: [2.7, 3.35, 0.475]}
      - {action: "NAVIGATE(side_table_1)", goal: [5.4, 1.22]}
      - {action: "PLACE(mug_1,on,side_table_1)", goal: [5.51, 0.51, 0.63]}
  - id: te_021
    scene: bedroom_05
    text: "fetch the yellow towel from the wardrobe and lay it on the dresser"
    tags: [attribute, missing_step, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(towel_2)", goal: [1.02, 1.35]}
      - {action: "OPEN(wardrobe_1)", goal: [0.63, 1.5, 1.2]}
      - {action: "PICK(towel_2)", goal: [0.35, 1.85, 1.025]}
      - {action: "NAVIGATE(dresser_1)", goal: [1.59, 0.92]}
      - {action: "PLACE(towel_2,on,dresser_1)", goal: [1.59, 0.26, 0.93]}
  - id: te_022
    scene: bedroom_05
    text: "cn you put the keys inside teh box on the dresser"
    tags: [synonym, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(keys_1)", goal: [1.74, 0.92]}
      - {action: "PICK(keys_1)", goal: [1.7, 0.35, 0.86]}
      - {action: "NAVIGATE(box_1)", goal: [1.2, 0.92]}
      - {action: "PLACE(keys_1,in,box_1)", goal: [1.2, 0.3, 0.925]}
  - id: te_023
    scene: kitchen_04
    text: "pop the green apple in the fridge and shut the fridge afterwards"
    tags: [attribute, synonym, sequencing, multi_step]
    gold:
      - {action: "NAVIGATE(apple_2)", goal: [3.075, 2.33]}
      - {action: "PICK(apple_2)", goal: [3.15, 2.95, 0.79]}
      - {action: "NAVIGATE(fridge_1)", goal: [1.12, 3.967]}
      - {action: "PLACE(apple_2,in,fridge_1)", goal: [0.45, 4.1, 0.9]}
      - {action: "CLOSE(fridge_1)", goal: [0.73, 4.1, 1.08]}
  - id: te_024
    scene: kitchen_03
    text: "once you've poured some milk into the white cup, put the milk back in the refrigerator"
    tags: [missing_step, sequencing, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(milk_1)", goal: [3.45, 4.88]}
      - {action: "OPEN(fridge_1)", goal: [3.45, 5.27, 1.08]}
      - {action: "PICK(milk_1)", goal: [3.35, 5.55, 1.125]}
      - {action: "NAVIGATE(cup_1)", goal: [4.24, 3.77]}
      - {action: "POUR(milk_1,cup_1)", goal: [4.25, 3.2, 1.14]}
      - {action: "NAVIGATE(fridge_1)", goal: [3.45, 4.88]}
      - {action: "PLACE(milk_1,in,fridge_1)", goal: [3.45, 5.55, 0.9]}
  - id: te_025
    scene: living_room_04
    text: "the blue vase should go inside the cabinet, it keeps getting knocked over"
    tags: [paraphrase, missing_step, synonym, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(vase_1)", goal: [7.08, 3.2]}
      - {action: "PICK(vase_1)", goal: [7.65, 3.2, 1.0]}
      - {action: "NAVIGATE(cabinet_1)", goal: [7.08, 3.74]}
      - {action: "OPEN(cabinet_1)", goal: [7.47, 3.6, 0.51]}
      - {action: "PLACE(vase_1,in,cabinet_1)", goal: [7.75, 3.6, 0.425]}
  - id: te_026
    scene: bedroom_04
    text: "shift the white mug from the bedside table across to the side table"
    tags: [attribute, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(mug_2)", goal: [0.87, 1.433]}
      - {action: "PICK(mug_2)", goal: [0.35, 1.47, 0.605]}
      - {action: "NAVIGATE(side_table_1)", goal: [6.283, 1.02]}
      - {action: "PLACE(mug_2,on,side_table_1)", goal: [6.21, 0.46, 0.63]}
  - id: te_027
    scene: living_room_03
    text: "the lamp's on for no reason, kill it"
    tags: [synonym, paraphrase, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(lamp_1)", goal: [0.895, 4.1]}
      - {action: "TURN_OFF(lamp_1)", goal: [0.3, 4.1, 1.45]}
  - id: te_028
    scene: bedroom_01
    text: "approach the white bed"
    tags: [navigation, attribute]
    gold:
      - {action: "NAVIGATE(bed_1)", goal: [3.72, 3.5]}
  - id: te_029
    scene: bedroom_02
    text: "i need the white towel out of the closet, leave it on the armchair"
    tags: [attribute, synonym, paraphrase, multi_step]
    gold:
      - {action: "NAVIGATE(towel_1)", goal: [3.9, 1.02]}
      - {action: "PICK(towel_1)", goal: [3.8, 0.4, 0.925]}
      - {action: "NAVIGATE(armchair_1)", goal: [0.867, 1.32]}
      - {action: "PLACE(towel_1,on,armchair_1)", goal: [0.99, 0.56, 0.98]}
  - id: te_030
    scene: living_room_05
    text: "scoot over to the white lamp"
    tags: [navigation, attribute]
    gold:
      - {action: "NAVIGATE(lamp_1)", goal: [0.755, 0.392]}
