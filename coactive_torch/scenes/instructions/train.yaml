# train.yaml: gold goals annotated by tools/annotate_goals.py; this file is the source of truth.
# Items tagged ambiguous (tr_amb_*) act on an object with a twin of its category within 0.6 m
# (coactive_torch/data/ambiguity.py; each note names the twin): a correction toward the twin is
# either a wrong referent (grounding) or another standing or placing spot (planning).
split: train
instructions:
  - id: tr_001
    scene: kitchen_03
    text: "after switching off the kettle, put the green mug in the sink"
    tags: [synonym, sequencing, multi_step]
    gold:
      - {action: "NAVIGATE(kettle_1)", goal: [5.98, 2.4]}
      - {action: "TURN_OFF(kettle_1)", goal: [6.6, 2.4, 1.14]}
      - {action: "NAVIGATE(mug_1)", goal: [3.92, 3.77]}
      - {action: "PICK(mug_1)", goal: [4.0, 3.2, 0.955]}
      - {action: "NAVIGATE(sink_1)", goal: [5.117, 4.98]}
      - {action: "PLACE(mug_1,in,sink_1)", goal: [5.25, 5.65, 0.45]}
  - id: tr_002
    scene: bedroom_01
    text: "quietly switch off the lamp on the nightstand with the tumbler"
    tags: [spatial_relation, synonym, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(lamp_2)", goal: [3.7, 3.63]}
      - {action: "TURN_OFF(lamp_2)", goal: [3.7, 4.35, 0.97]}
  - id: tr_003
    scene: kitchen_03
    text: "refrigerator. now."
    tags: [navigation, synonym]
    gold:
      - {action: "NAVIGATE(fridge_1)", goal: [3.45, 4.88]}
  - id: tr_004
    scene: living_room_04
    text: "move the blue book from the bookshelf onto the side table"
    tags: [attribute, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(book_2)", goal: [1.5, 0.82]}
      - {action: "PICK(book_2)", goal: [1.5, 0.25, 1.12]}
      - {action: "NAVIGATE(side_table_1)", goal: [4.31, 1.07]}
      - {action: "PLACE(book_2,on,side_table_1)", goal: [4.31, 0.26, 0.63]}
  - id: tr_005
    scene: bedroom_02
    text: "turn off the yellow lamp, then turn on the white one"
    tags: [attribute, sequencing, multi_step]
    gold:
      - {action: "NAVIGATE(lamp_1)", goal: [0.87, 4.475]}
      - {action: "TURN_OFF(lamp_1)", goal: [0.15, 4.5, 0.97]}
      - {action: "NAVIGATE(lamp_2)", goal: [0.87, 1.85]}
      - {action: "TURN_ON(lamp_2)", goal: [0.15, 1.85, 0.97]}
  - id: tr_006
    scene: bedroom_03
    text: "Put the blue toy that's on the bed up on the shelf."
    tags: [attribute, spatial_relation, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(toy_2)", goal: [2.32, 3.2]}
      - {action: "PICK(toy_2)", goal: [1.6, 3.2, 0.575]}
      - {action: "NAVIGATE(bookshelf_1)", goal: [3.68, 2.0]}
      - {action: "PLACE(toy_2,on,bookshelf_1)", goal: [4.29, 1.99, 1.08]}
  - id: tr_007
    scene: living_room_02
    text: "can you come stand by the armchair"
    tags: [navigation, paraphrase, chatty]
    gold:
      - {action: "NAVIGATE(armchair_1)", goal: [1.745, 3.0]}
  - id: tr_008
    scene: kitchen_04
    text: "get the plate out of the cupboard and put it on the table"
    tags: [missing_step, spatial_relation, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(plate_1)", goal: [2.533, 1.02]}
      - {action: "OPEN(cabinet_1)", goal: [2.4, 0.63, 0.54]}
      - {action: "PICK(plate_1)", goal: [2.4, 0.3, 0.46]}
      - {action: "NAVIGATE(dining_table_1)", goal: [2.43, 3.21]}
      - {action: "PLACE(plate_1,on,dining_table_1)", goal: [3.31, 3.21, 0.83]}
  - id: tr_009
    scene: kitchen_01
    text: "go to the fridge please"
    tags: [navigation, chatty]
    gold:
      - {action: "NAVIGATE(fridge_1)", goal: [0.533, 1.12]}
  - id: tr_010
    scene: kitchen_04
    text: "put the black kettle on the stove and turn the stove on"
    tags: [sequencing, multi_step]
    gold:
      - {action: "NAVIGATE(kettle_1)", goal: [1.02, 0.475]}
      - {action: "PICK(kettle_1)", goal: [0.35, 0.25, 1.01]}
      - {action: "NAVIGATE(stove_1)", goal: [1.02, 1.31]}
      - {action: "PLACE(kettle_1,on,stove_1)", goal: [0.11, 1.31, 0.98]}
      - {action: "TURN_ON(stove_1)", goal: [0.62, 1.325, 0.85]}
  - id: tr_011
    scene: kitchen_05
    text: "switch the coffee maker off, then fetch the glass from the breakfast bar and leave it on the worktop next to the sink"
    tags: [synonym, sequencing, spatial_relation, multi_step]
    gold:
      - {action: "NAVIGATE(coffee_maker_1)", goal: [2.0, 5.98]}
      - {action: "TURN_OFF(coffee_maker_1)", goal: [2.0, 6.655, 1.2]}
      - {action: "NAVIGATE(glass_1)", goal: [3.0, 3.68]}
      - {action: "PICK(glass_1)", goal: [3.0, 4.25, 0.99]}
      - {action: "NAVIGATE(counter_1)", goal: [2.51, 5.98]}
      - {action: "PLACE(glass_1,on,counter_1)", goal: [2.51, 6.69, 0.98]}
  - id: tr_012
    scene: kitchen_03
    text: "put the green apple from the refrigerator next to the yellow bowl on the island"
    tags: [attribute, missing_step, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(apple_2)", goal: [3.45, 4.88]}
      - {action: "OPEN(fridge_1)", goal: [3.45, 5.27, 1.08]}
      - {action: "PICK(apple_2)", goal: [3.6, 5.7, 0.84]}
      - {action: "NAVIGATE(bowl_1)", goal: [4.8, 3.77]}
      - {action: "PLACE(apple_2,near,bowl_1)", goal: [4.8, 2.975, 1.05]}
  - id: tr_013
    scene: kitchen_02
    text: "pour milk from the fridge into the yellow cup then put the milk back"
    tags: [missing_step, sequencing, paraphrase, multi_step]
    gold:
      - {action: "NAVIGATE(milk_1)", goal: [0.4, 3.88]}
      - {action: "OPEN(fridge_1)", goal: [0.4, 4.27, 1.08]}
      - {action: "PICK(milk_1)", goal: [0.4, 4.55, 1.125]}
      - {action: "NAVIGATE(cup_1)", goal: [2.92, 2.42]}
      - {action: "POUR(milk_1,cup_1)", goal: [2.5, 1.85, 0.99]}
      - {action: "NAVIGATE(fridge_1)", goal: [0.4, 3.88]}
      - {action: "PLACE(milk_1,in,fridge_1)", goal: [0.4, 4.55, 0.9]}
  - id: tr_014
    scene: living_room_01
    text: "would you take the book that's on the side table over to the armchair"
    tags: [chatty, paraphrase, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(book_1)", goal: [2.27, 4.017]}
      - {action: "PICK(book_1)", goal: [1.6, 4.1, 0.57]}
      - {action: "NAVIGATE(armchair_1)", goal: [0.463, 1.358]}
      - {action: "PLACE(book_1,on,armchair_1)", goal: [1.071, 0.749, 0.98]}
  - id: tr_015
    scene: bedroom_04
    text: "carry the book on the side table over to the nightstand with the white mug on it"
    tags: [spatial_relation, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(book_1)", goal: [6.27, 1.02]}
      - {action: "PICK(book_1)", goal: [6.27, 0.3, 0.57]}
      - {action: "NAVIGATE(nightstand_2)", goal: [0.87, 1.433]}
      - {action: "PLACE(book_1,on,nightstand_2)", goal: [0.21, 1.41, 0.63]}
  - id: tr_016
    scene: bedroom_02
    text: "put teh mug from the desk in the garbage"
    tags: [synonym, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [4.88, 3.4]}
      - {action: "PICK(mug_1)", goal: [5.45, 3.4, 0.805]}
      - {action: "NAVIGATE(trash_can_1)", goal: [5.18, 2.6]}
      - {action: "PLACE(mug_1,in,trash_can_1)", goal: [5.75, 2.6, 0.25]}
  - id: tr_017
    scene: kitchen_05
    text: "bring the red mug from the dining table to the basin"
    tags: [attribute, spatial_relation, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(mug_3)", goal: [6.5, 2.52]}
      - {action: "PICK(mug_3)", goal: [6.55, 1.95, 0.815]}
      - {action: "NAVIGATE(sink_1)", goal: [3.467, 5.98]}
      - {action: "PLACE(mug_3,in,sink_1)", goal: [3.6, 6.65, 0.45]}
  - id: tr_018
    scene: living_room_04
    text: "the yellow mug on the coffee table belongs in the cabinet"
    tags: [paraphrase, missing_step, multi_step]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [1.7, 6.02]}
      - {action: "PICK(mug_1)", goal: [1.75, 5.4, 0.475]}
      - {action: "NAVIGATE(cabinet_1)", goal: [7.08, 3.74]}
      - {action: "OPEN(cabinet_1)", goal: [7.47, 3.6, 0.51]}
      - {action: "PLACE(mug_1,in,cabinet_1)", goal: [7.75, 3.6, 0.425]}
  - id: tr_019
    scene: kitchen_05
    text: "open the tall cabinet next to the fridge, take out the yellow box and put it on the island"
    tags: [spatial_relation, attribute, sequencing, multi_step]
    gold:
      - {action: "NAVIGATE(cabinet_1)", goal: [1.3, 5.98]}
      - {action: "OPEN(cabinet_1)", goal: [1.3, 6.37, 1.26]}
      - {action: "PICK(box_2)", goal: [1.5, 6.7, 1.15]}
      - {action: "NAVIGATE(kitchen_island_1)", goal: [4.92, 4.6]}
      - {action: "PLACE(box_2,on,kitchen_island_1)", goal: [4.16, 4.61, 1.0]}
  - id: tr_020
    scene: bedroom_01
    text: "move my phone from the bedside table to the dresser, thanks"
    tags: [synonym, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(phone_1)", goal: [0.655, 4.15]}
      - {action: "PICK(phone_1)", goal: [1.3, 4.15, 0.555]}
      - {action: "NAVIGATE(dresser_1)", goal: [0.92, 1.21]}
      - {action: "PLACE(phone_1,on,dresser_1)", goal: [0.26, 1.21, 0.98]}
  - id: tr_021
    scene: kitchen_04
    text: "throw out the brown bottle"
    tags: [attribute, synonym, paraphrase, multi_step]
    gold:
      - {action: "NAVIGATE(bottle_2)", goal: [1.02, 0.65]}
      - {action: "PICK(bottle_2)", goal: [0.45, 0.65, 1.04]}
      - {action: "NAVIGATE(trash_can_1)", goal: [4.15, 0.895]}
      - {action: "PLACE(bottle_2,in,trash_can_1)", goal: [4.15, 0.3, 0.3]}
  - id: tr_022
    scene: living_room_02
    text: "fetch the blue mug and set it on the bookshelf"
    tags: [attribute, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(mug_2)", goal: [4.02, 3.3]}
      - {action: "PICK(mug_2)", goal: [3.3, 3.35, 0.475]}
      - {action: "NAVIGATE(bookshelf_1)", goal: [5.81, 4.73]}
      - {action: "PLACE(mug_2,on,bookshelf_1)", goal: [5.81, 5.44, 1.08]}
  - id: tr_023
    scene: living_room_01
    text: "could you switch on the lamp? it's getting dark in here"
    tags: [synonym, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(lamp_1)", goal: [0.895, 4.3]}
      - {action: "TURN_ON(lamp_1)", goal: [0.3, 4.3, 1.45]}
  - id: tr_024
    scene: living_room_04
    text: "open the cabinet and put the green bottle in it, then shut it"
    tags: [sequencing, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(cabinet_1)", goal: [7.08, 3.74]}
      - {action: "OPEN(cabinet_1)", goal: [7.47, 3.6, 0.51]}
      - {action: "PICK(bottle_1)", goal: [7.65, 3.95, 1.0]}
      - {action: "PLACE(bottle_1,in,cabinet_1)", goal: [7.75, 3.6, 0.425]}
      - {action: "CLOSE(cabinet_1)", goal: [7.47, 3.6, 0.51]}
  - id: tr_025
    scene: bedroom_01
    text: "cud you grab teh keys off the dresser n put them in the red box"
    tags: [attribute, synonym, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(keys_1)", goal: [0.92, 0.9]}
      - {action: "PICK(keys_1)", goal: [0.35, 0.9, 0.91]}
      - {action: "NAVIGATE(box_1)", goal: [0.92, 1.3]}
      - {action: "PLACE(keys_1,in,box_1)", goal: [0.3, 1.35, 0.95]}
  - id: tr_026
    scene: bedroom_04
    text: "switch off the lamp next to the red mug"
    tags: [spatial_relation, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(lamp_1)", goal: [0.87, 4.233]}
      - {action: "TURN_OFF(lamp_1)", goal: [0.13, 4.25, 1.02]}
  - id: tr_027
    scene: bedroom_03
    text: "go stand near the bed"
    tags: [navigation]
    gold:
      - {action: "NAVIGATE(bed_1)", goal: [2.32, 3.5]}
  - id: tr_028
    scene: bedroom_02
    text: "lay the blue towel out on the bed, it's in the wardrobe"
    tags: [attribute, synonym, paraphrase, multi_step]
    gold:
      - {action: "NAVIGATE(towel_2)", goal: [4.6, 1.02]}
      - {action: "PICK(towel_2)", goal: [4.6, 0.4, 0.925]}
      - {action: "NAVIGATE(bed_1)", goal: [2.42, 3.21]}
      - {action: "PLACE(towel_2,on,bed_1)", goal: [1.66, 3.21, 0.63]}
  - id: tr_029
    scene: kitchen_04
    text: "Milk in the red cup please, then milk back in the fridge."
    tags: [paraphrase, sequencing, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(milk_1)", goal: [1.12, 3.967]}
      - {action: "PICK(milk_1)", goal: [0.45, 4.3, 1.225]}
      - {action: "NAVIGATE(cup_1)", goal: [1.02, 2.7]}
      - {action: "POUR(milk_1,cup_1)", goal: [0.45, 2.7, 1.14]}
      - {action: "NAVIGATE(fridge_1)", goal: [1.12, 3.967]}
      - {action: "PLACE(milk_1,in,fridge_1)", goal: [0.45, 4.1, 0.9]}
  - id: tr_030
    scene: kitchen_01
    text: "grab the blue mug off the island and drop it in the sink"
    tags: [attribute, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(mug_2)", goal: [2.24, 1.58]}
      - {action: "PICK(mug_2)", goal: [2.3, 2.15, 0.955]}
      - {action: "NAVIGATE(sink_1)", goal: [2.533, 1.02]}
      - {action: "PLACE(mug_2,in,sink_1)", goal: [2.4, 0.35, 0.45]}
  - id: tr_031
    scene: living_room_04
    text: "walk over to the small plant"
    tags: [navigation, attribute, synonym]
    gold:
      - {action: "NAVIGATE(plant_2)", goal: [7.6, 1.02]}
  - id: tr_032
    scene: living_room_02
    text: "hey robot, when you get a sec, could you move the white cup from the side table over to the coffee table?"
    tags: [chatty, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(cup_1)", goal: [5.4, 1.22]}
      - {action: "PICK(cup_1)", goal: [5.58, 0.65, 0.595]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [3.26, 2.48]}
      - {action: "PLACE(cup_1,on,coffee_table_1)", goal: [3.26, 3.21, 0.5]}
  - id: tr_033
    scene: bedroom_04
    text: "can you bring the remote over to the bed? it's on the dresser"
    tags: [synonym, chatty, paraphrase, multi_step]
    gold:
      - {action: "NAVIGATE(remote_1)", goal: [6.08, 2.05]}
      - {action: "PICK(remote_1)", goal: [6.6, 2.05, 0.815]}
      - {action: "NAVIGATE(bed_1)", goal: [2.52, 2.75]}
      - {action: "PLACE(remote_1,on,bed_1)", goal: [1.76, 2.76, 0.68]}
  - id: tr_034
    scene: living_room_03
    text: "the phone on the desk keeps buzzing, move it next to the remote"
    tags: [paraphrase, chatty, multi_step]
    gold:
      - {action: "NAVIGATE(phone_1)", goal: [4.02, 1.12]}
      - {action: "PICK(phone_1)", goal: [3.75, 0.5, 0.755]}
      - {action: "NAVIGATE(remote_1)", goal: [2.695, 2.85]}
      - {action: "PLACE(phone_1,near,remote_1)", goal: [2.15, 2.525, 0.5]}
  - id: tr_035
    scene: kitchen_03
    text: "open up the microwave. white cup goes in there."
    tags: [sequencing, paraphrase, multi_step]
    gold:
      - {action: "NAVIGATE(microwave_1)", goal: [5.98, 5.0]}
      - {action: "OPEN(microwave_1)", goal: [6.545, 5.0, 1.08]}
      - {action: "NAVIGATE(cup_1)", goal: [4.24, 3.77]}
      - {action: "PICK(cup_1)", goal: [4.25, 3.2, 0.945]}
      - {action: "NAVIGATE(microwave_1)", goal: [5.98, 5.0]}
      - {action: "PLACE(cup_1,in,microwave_1)", goal: [6.75, 5.0, 1.05]}
  - id: tr_036
    scene: kitchen_02
    text: "load the two mugs from the counter into the dishwasher"
    tags: [spatial_relation, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [5.5, 3.98]}
      - {action: "PICK(mug_1)", goal: [5.5, 4.55, 0.955]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [4.95, 3.98]}
      - {action: "PLACE(mug_1,in,dishwasher_1)", goal: [5.05, 4.65, 0.425]}
      - {action: "NAVIGATE(mug_2)", goal: [5.567, 3.98]}
      - {action: "PICK(mug_2)", goal: [5.8, 4.55, 0.955]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [4.95, 3.98]}
      - {action: "PLACE(mug_2,in,dishwasher_1)", goal: [5.05, 4.65, 0.425]}
  - id: tr_037
    scene: bedroom_02
    text: "hey, could you go wait next to the armchair for a sec?"
    tags: [navigation, chatty, paraphrase]
    gold:
      - {action: "NAVIGATE(armchair_1)", goal: [1.0, 1.32]}
  - id: tr_038
    scene: bedroom_01
    text: "closet pls"
    tags: [navigation, chatty]
    gold:
      - {action: "NAVIGATE(wardrobe_1)", goal: [3.98, 1.2]}
  - id: tr_039
    scene: living_room_03
    text: "turn the tv on and after that bring the remote over to the couch"
    tags: [synonym, sequencing, multi_step]
    gold:
      - {action: "NAVIGATE(tv_1)", goal: [4.13, 2.74]}
      - {action: "TURN_ON(tv_1)", goal: [4.75, 2.6, 1.05]}
      - {action: "NAVIGATE(remote_1)", goal: [2.695, 2.6]}
      - {action: "PICK(remote_1)", goal: [2.15, 2.3, 0.435]}
      - {action: "NAVIGATE(sofa_1)", goal: [1.37, 2.6]}
      - {action: "PLACE(remote_1,on,sofa_1)", goal: [0.61, 2.61, 0.93]}
  - id: tr_040
    scene: bedroom_01
    text: "It's chilly in here - take the blanket out of the wardrobe and spread it on the bed"
    tags: [missing_step, chatty, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(blanket_1)", goal: [3.98, 1.2]}
      - {action: "OPEN(wardrobe_1)", goal: [4.37, 1.2, 1.2]}
      - {action: "PICK(blanket_1)", goal: [4.65, 1.0, 1.075]}
      - {action: "NAVIGATE(bed_1)", goal: [2.51, 2.08]}
      - {action: "PLACE(blanket_1,on,bed_1)", goal: [2.51, 2.84, 0.63]}
  - id: tr_041
    scene: kitchen_04
    text: "I need you at the sink"
    tags: [navigation, paraphrase]
    gold:
      - {action: "NAVIGATE(sink_1)", goal: [1.02, 1.967]}
  - id: tr_042
    scene: bedroom_03
    text: "blanket from the wardrobe onto the bed, please"
    tags: [missing_step, synonym, chatty, paraphrase, multi_step]
    gold:
      - {action: "NAVIGATE(blanket_1)", goal: [3.6, 2.98]}
      - {action: "OPEN(wardrobe_1)", goal: [3.6, 3.37, 1.2]}
      - {action: "PICK(blanket_1)", goal: [3.6, 3.62, 0.975]}
      - {action: "NAVIGATE(bed_1)", goal: [2.32, 3.485]}
      - {action: "PLACE(blanket_1,on,bed_1)", goal: [1.56, 3.485, 0.58]}
  - id: tr_043
    scene: living_room_01
    text: "go to the lamp in the corner, please"
    tags: [navigation, chatty]
    gold:
      - {action: "NAVIGATE(lamp_1)", goal: [0.895, 4.3]}
  - id: tr_044
    scene: living_room_01
    text: "switch off the telly and put the remote on the coffee table"
    tags: [synonym, sequencing, multi_step]
    gold:
      - {action: "NAVIGATE(tv_1)", goal: [5.055, 2.5]}
      - {action: "TURN_OFF(tv_1)", goal: [5.67, 2.5, 1.15]}
      - {action: "NAVIGATE(remote_1)", goal: [2.47, 1.75]}
      - {action: "PICK(remote_1)", goal: [1.7, 1.75, 0.865]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [3.72, 2.5]}
      - {action: "PLACE(remote_1,on,coffee_table_1)", goal: [3.01, 2.51, 0.53]}
  - id: tr_045
    scene: kitchen_02
    text: "Go to the kitchen table please."
    tags: [navigation, synonym, chatty]
    gold:
      - {action: "NAVIGATE(dining_table_1)", goal: [2.5, 2.42]}
  - id: tr_046
    scene: kitchen_01
    text: "get the milk out of the fridge and pour some into the cup"
    tags: [missing_step, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(milk_1)", goal: [0.533, 1.12]}
      - {action: "OPEN(fridge_1)", goal: [0.4, 0.73, 1.08]}
      - {action: "PICK(milk_1)", goal: [0.3, 0.45, 1.025]}
      - {action: "NAVIGATE(cup_1)", goal: [2.24, 1.58]}
      - {action: "POUR(milk_1,cup_1)", goal: [2.55, 2.15, 1.14]}
  - id: tr_047
    scene: kitchen_03
    text: "the blue plate on the table needs to go in the dishwasher"
    tags: [missing_step, paraphrase, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(plate_1)", goal: [1.3, 3.68]}
      - {action: "PICK(plate_1)", goal: [1.3, 4.3, 0.76]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [5.98, 2.95]}
      - {action: "OPEN(dishwasher_1)", goal: [6.37, 2.95, 0.51]}
      - {action: "PLACE(plate_1,in,dishwasher_1)", goal: [6.65, 2.95, 0.425]}
  - id: tr_048
    scene: living_room_02
    text: "turn on the lamp next to the plant. also, the magazine goes on the couch"
    tags: [spatial_relation, synonym, paraphrase, sequencing, multi_step]
    gold:
      - {action: "NAVIGATE(lamp_2)", goal: [0.995, 4.0]}
      - {action: "TURN_ON(lamp_2)", goal: [0.4, 4.0, 1.45]}
      - {action: "NAVIGATE(magazine_1)", goal: [1.98, 3.08]}
      - {action: "PICK(magazine_1)", goal: [2.6, 3.08, 0.425]}
      - {action: "NAVIGATE(sofa_1)", goal: [3.171, 2.445]}
      - {action: "PLACE(magazine_1,on,sofa_1)", goal: [2.99, 1.685, 0.93]}
  - id: tr_049
    scene: bedroom_03
    text: "pick up the book on the nightstand and put it on the bed"
    tags: [spatial_relation, multi_step]
    gold:
      - {action: "NAVIGATE(book_1)", goal: [0.87, 2.525]}
      - {action: "PICK(book_1)", goal: [0.33, 2.55, 0.515]}
      - {action: "NAVIGATE(bed_1)", goal: [2.32, 3.485]}
      - {action: "PLACE(book_1,on,bed_1)", goal: [1.56, 3.485, 0.58]}
  - id: tr_050
    scene: living_room_03
    text: "take the mug and the cup off the desk and put them on the coffee table"
    tags: [multi_step]
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [4.02, 1.12]}
      - {action: "PICK(mug_1)", goal: [3.95, 0.55, 0.805]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [1.305, 2.6]}
      - {action: "PLACE(mug_1,on,coffee_table_1)", goal: [1.985, 2.61, 0.5]}
      - {action: "NAVIGATE(cup_1)", goal: [4.15, 1.12]}
      - {action: "PICK(cup_1)", goal: [4.15, 0.55, 0.795]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [1.305, 2.6]}
      - {action: "PLACE(cup_1,on,coffee_table_1)", goal: [1.985, 2.61, 0.5]}
  - id: tr_051
    scene: kitchen_05
    text: "white mug needs washing, put it in the dishwasher"
    tags: [attribute, missing_step, paraphrase, multi_step]
    gold:
      - {action: "NAVIGATE(mug_2)", goal: [2.36, 5.98]}
      - {action: "PICK(mug_2)", goal: [2.5, 6.55, 0.955]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [4.2, 5.98]}
      - {action: "OPEN(dishwasher_1)", goal: [4.3, 6.37, 0.51]}
      - {action: "PLACE(mug_2,in,dishwasher_1)", goal: [4.3, 6.65, 0.425]}
  - id: tr_052
    scene: kitchen_02
    text: "fetch the mug sitting on top of the cupboard and set it on the table"
    tags: [spatial_relation, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(mug_3)", goal: [4.98, 2.85]}
      - {action: "PICK(mug_3)", goal: [5.6, 2.85, 0.955]}
      - {action: "NAVIGATE(dining_table_1)", goal: [3.62, 1.733]}
      - {action: "PLACE(mug_3,on,dining_table_1)", goal: [2.86, 1.61, 0.83]}
  - id: tr_053
    scene: living_room_03
    text: "could u go to teh bookcase"
    tags: [navigation, chatty]
    gold:
      - {action: "NAVIGATE(bookshelf_1)", goal: [3.5, 3.68]}
  - id: tr_054
    scene: bedroom_03
    text: "go over by the toy shelf"
    tags: [navigation, synonym]
    gold:
      - {action: "NAVIGATE(bookshelf_1)", goal: [3.68, 2.0]}
  - id: tr_055
    scene: kitchen_01
    text: "first the blue mug into the dishwasher, then the red one as well"
    tags: [attribute, missing_step, sequencing, paraphrase, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(mug_2)", goal: [2.24, 1.58]}
      - {action: "PICK(mug_2)", goal: [2.3, 2.15, 0.955]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [3.2, 1.02]}
      - {action: "OPEN(dishwasher_1)", goal: [3.1, 0.63, 0.51]}
      - {action: "PLACE(mug_2,in,dishwasher_1)", goal: [3.1, 0.35, 0.425]}
      - {action: "NAVIGATE(mug_1)", goal: [1.92, 1.58]}
      - {action: "PICK(mug_1)", goal: [2.0, 2.15, 0.955]}
      - {action: "NAVIGATE(dishwasher_1)", goal: [3.2, 1.02]}
      - {action: "PLACE(mug_1,in,dishwasher_1)", goal: [3.1, 0.35, 0.425]}
  - id: tr_056
    scene: kitchen_01
    text: "Put the bowl that's on the island in the cabinet."
    tags: [spatial_relation, multi_step]
    gold:
      - {action: "NAVIGATE(bowl_1)", goal: [2.88, 3.22]}
      - {action: "PICK(bowl_1)", goal: [2.9, 2.6, 0.94]}
      - {action: "NAVIGATE(cabinet_1)", goal: [3.98, 2.75]}
      - {action: "PLACE(bowl_1,in,cabinet_1)", goal: [4.65, 2.5, 0.45]}
  - id: tr_057
    scene: living_room_04
    text: "go to the couch by the coffee table"
    tags: [navigation, spatial_relation, synonym]
    gold:
      - {action: "NAVIGATE(sofa_1)", goal: [2.38, 4.267]}
  - id: tr_058
    scene: living_room_01
    text: "head over to the settee"
    tags: [navigation, synonym]
    gold:
      - {action: "NAVIGATE(sofa_1)", goal: [2.47, 1.767]}
  - id: tr_059
    scene: kitchen_02
    text: "turn off the coffee maker on the cabinet, and while you're there take the white bowl out and put it on the table"
    tags: [attribute, sequencing, chatty, paraphrase, synonym, multi_step]
    gold:
      - {action: "NAVIGATE(coffee_maker_1)", goal: [4.98, 3.2]}
      - {action: "TURN_OFF(coffee_maker_1)", goal: [5.605, 3.2, 1.2]}
      - {action: "PICK(bowl_1)", goal: [5.7, 2.6, 0.485]}
      - {action: "NAVIGATE(dining_table_1)", goal: [3.62, 1.733]}
      - {action: "PLACE(bowl_1,on,dining_table_1)", goal: [2.86, 1.61, 0.83]}
  - id: tr_060
    scene: kitchen_05
    text: "go to the blue bin"
    tags: [navigation, synonym, attribute]
    gold:
      - {action: "NAVIGATE(trash_can_2)", goal: [0.92, 3.55]}
  - id: tr_amb_01
    scene: kitchen_01
    text: "head for the mug by the banana"
    tags: [navigation, spatial_relation, synonym, ambiguous]
    note: "mug_2 (blue) stands 0.3 m from mug_1 on the island"
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [1.92, 1.58]}
  - id: tr_amb_02
    scene: kitchen_01
    text: "pick up the mug next to the white cup"
    tags: [spatial_relation, attribute, multi_step, ambiguous]
    note: "mug_1 (red) stands 0.3 m from mug_2 on the island"
    gold:
      - {action: "NAVIGATE(mug_2)", goal: [2.24, 1.58]}
      - {action: "PICK(mug_2)", goal: [2.3, 2.15, 0.955]}
  - id: tr_amb_03
    scene: kitchen_02
    text: "take the white mug off the counter and leave it in the sink"
    tags: [attribute, multi_step, ambiguous]
    note: "mug_1 (red) stands 0.3 m from mug_2 on counter_3"
    gold:
      - {action: "NAVIGATE(mug_2)", goal: [5.567, 3.98]}
      - {action: "PICK(mug_2)", goal: [5.8, 4.55, 0.955]}
      - {action: "NAVIGATE(sink_1)", goal: [4.217, 3.98]}
      - {action: "PLACE(mug_2,in,sink_1)", goal: [4.35, 4.65, 0.45]}
  - id: tr_amb_04
    scene: kitchen_02
    text: "wander over to the red mug"
    tags: [navigation, attribute, paraphrase, ambiguous]
    note: "mug_2 (white) stands 0.3 m from mug_1 on counter_3"
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [5.5, 3.98]}
  - id: tr_amb_05
    scene: kitchen_02
    text: "I want the blue bowl from the cabinet washed, so leave it in the sink"
    tags: [attribute, paraphrase, multi_step, ambiguous]
    note: "bowl_1 (white) sits 0.3 m from bowl_2 in cabinet_1"
    gold:
      - {action: "NAVIGATE(bowl_2)", goal: [4.98, 2.9]}
      - {action: "PICK(bowl_2)", goal: [5.7, 2.9, 0.485]}
      - {action: "NAVIGATE(sink_1)", goal: [4.217, 3.98]}
      - {action: "PLACE(bowl_2,in,sink_1)", goal: [4.35, 4.65, 0.45]}
  - id: tr_amb_06
    scene: kitchen_04
    text: "set the blue bowl down on the dining table"
    tags: [attribute, multi_step, ambiguous]
    note: "bowl_1 (yellow) sits 0.35 m from bowl_2 on cabinet_1"
    gold:
      - {action: "NAVIGATE(bowl_2)", goal: [2.55, 1.02]}
      - {action: "PICK(bowl_2)", goal: [2.55, 0.4, 0.935]}
      - {action: "NAVIGATE(dining_table_1)", goal: [2.43, 3.21]}
      - {action: "PLACE(bowl_2,on,dining_table_1)", goal: [3.31, 3.21, 0.83]}
  - id: tr_amb_07
    scene: kitchen_04
    text: "wash the red apple: into the sink with it"
    tags: [attribute, paraphrase, multi_step, ambiguous]
    note: "apple_2 (green) lies 0.15 m from apple_1 on the dining table"
    gold:
      - {action: "NAVIGATE(apple_1)", goal: [2.43, 2.95]}
      - {action: "PICK(apple_1)", goal: [3.0, 2.95, 0.79]}
      - {action: "NAVIGATE(sink_1)", goal: [1.02, 1.967]}
      - {action: "PLACE(apple_1,in,sink_1)", goal: [0.35, 2.1, 0.45]}
  - id: tr_amb_08
    scene: kitchen_04
    text: "stand by the yellow bowl for a moment"
    tags: [navigation, attribute, chatty, ambiguous]
    note: "bowl_2 (blue) sits 0.35 m from bowl_1 on cabinet_1"
    gold:
      - {action: "NAVIGATE(bowl_1)", goal: [2.267, 1.02]}
  - id: tr_amb_09
    scene: kitchen_05
    text: "grab the mug nearest the coffee maker and bring it to the island"
    tags: [spatial_relation, synonym, multi_step, ambiguous]
    note: "mug_2 (white) stands 0.2 m from mug_1 on counter_1"
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [2.3, 5.98]}
      - {action: "PICK(mug_1)", goal: [2.3, 6.55, 0.955]}
      - {action: "NAVIGATE(kitchen_island_1)", goal: [4.92, 4.6]}
      - {action: "PLACE(mug_1,on,kitchen_island_1)", goal: [4.16, 4.61, 1.0]}
  - id: tr_amb_10
    scene: kitchen_05
    text: "the banana is off, drop it in the green bin"
    tags: [attribute, synonym, paraphrase, multi_step, ambiguous]
    note: "trash_can_2 (blue) stands 0.55 m from trash_can_1"
    gold:
      - {action: "NAVIGATE(banana_1)", goal: [4.167, 3.68]}
      - {action: "PICK(banana_1)", goal: [4.2, 4.3, 0.945]}
      - {action: "NAVIGATE(trash_can_1)", goal: [0.92, 3.0]}
      - {action: "PLACE(banana_1,in,trash_can_1)", goal: [0.3, 3.0, 0.325]}
  - id: tr_amb_11
    scene: kitchen_05
    text: "fetch the red box from the tall cabinet and put it on the counter by the sink"
    tags: [attribute, missing_step, spatial_relation, multi_step, ambiguous]
    note: "box_2 (yellow) sits 0.4 m from box_1 in cabinet_1"
    gold:
      - {action: "NAVIGATE(box_1)", goal: [1.3, 5.98]}
      - {action: "OPEN(cabinet_1)", goal: [1.3, 6.37, 1.26]}
      - {action: "PICK(box_1)", goal: [1.1, 6.7, 1.15]}
      - {action: "NAVIGATE(counter_1)", goal: [2.51, 5.98]}
      - {action: "PLACE(box_1,on,counter_1)", goal: [2.51, 6.69, 0.98]}
  - id: tr_amb_12
    scene: living_room_02
    text: "carry the blue book from the bookshelf over to the side table"
    tags: [attribute, multi_step, ambiguous]
    note: "book_2 (green) lies 0.4 m from book_3 on the bookshelf"
    gold:
      - {action: "NAVIGATE(book_3)", goal: [5.8, 4.73]}
      - {action: "PICK(book_3)", goal: [5.8, 5.3, 1.02]}
      - {action: "NAVIGATE(side_table_1)", goal: [5.4, 1.22]}
      - {action: "PLACE(book_3,on,side_table_1)", goal: [5.51, 0.51, 0.63]}
  - id: tr_amb_13
    scene: living_room_02
    text: "please move next to the red mug on the coffee table"
    tags: [navigation, attribute, spatial_relation, chatty, ambiguous]
    note: "mug_2 (blue) stands 0.6 m from mug_1 on the coffee table"
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [1.98, 3.3]}
  - id: tr_amb_14
    scene: living_room_04
    text: "bring the book next to the clock down to the coffee table"
    tags: [spatial_relation, multi_step, ambiguous]
    note: "book_1 (red) lies 0.4 m from book_2 on the bookshelf"
    gold:
      - {action: "NAVIGATE(book_2)", goal: [1.5, 0.82]}
      - {action: "PICK(book_2)", goal: [1.5, 0.25, 1.12]}
      - {action: "NAVIGATE(coffee_table_1)", goal: [2.52, 4.7]}
      - {action: "PLACE(book_2,on,coffee_table_1)", goal: [1.81, 5.01, 0.5]}
  - id: tr_amb_15
    scene: living_room_04
    text: "clear the white bowl off the dining table into the cabinet"
    tags: [attribute, missing_step, paraphrase, multi_step, ambiguous]
    note: "bowl_1 (red) sits 0.45 m from bowl_2 on the dining table"
    gold:
      - {action: "NAVIGATE(bowl_2)", goal: [5.28, 5.725]}
      - {action: "PICK(bowl_2)", goal: [5.95, 5.75, 0.8]}
      - {action: "NAVIGATE(cabinet_1)", goal: [7.08, 3.74]}
      - {action: "OPEN(cabinet_1)", goal: [7.47, 3.6, 0.51]}
      - {action: "PLACE(bowl_2,in,cabinet_1)", goal: [7.75, 3.6, 0.425]}
  - id: tr_amb_16
    scene: living_room_04
    text: "red bowl, go there"
    tags: [navigation, attribute, paraphrase, ambiguous]
    note: "bowl_2 (white) sits 0.45 m from bowl_1 on the dining table"
    gold:
      - {action: "NAVIGATE(bowl_1)", goal: [5.28, 5.275]}
  - id: tr_amb_17
    scene: bedroom_01
    text: "tuck my phone into the blue box on the dresser"
    tags: [attribute, synonym, multi_step, ambiguous]
    note: "box_1 (red) stands 0.35 m from box_2 on the dresser"
    gold:
      - {action: "NAVIGATE(phone_1)", goal: [0.655, 4.15]}
      - {action: "PICK(phone_1)", goal: [1.3, 4.15, 0.555]}
      - {action: "NAVIGATE(box_2)", goal: [0.92, 1.6]}
      - {action: "PLACE(phone_1,in,box_2)", goal: [0.3, 1.7, 0.95]}
  - id: tr_amb_18
    scene: bedroom_01
    text: "could you go stand at the box closest to the keys"
    tags: [navigation, spatial_relation, chatty, ambiguous]
    note: "box_2 (blue) stands 0.35 m from box_1 on the dresser"
    gold:
      - {action: "NAVIGATE(box_1)", goal: [0.92, 1.3]}
