# Object categories known to the world, the domain and the seed lexicon.
#
# A scene may only use categories listed here; add a category here to use a new one.
#   kind:        furniture | appliance | item   (items are small, sit on or in a support)
#   affordances: any of
#       pickable   - the robot can PICK it
#       surface    - things can be PLACEd *on* it
#       container  - things can be PLACEd *in* it
#       openable   - OPEN / CLOSE apply; the scene gives state.open
#       switchable - TURN_ON / TURN_OFF apply; the scene gives state.on
#       pourable   - the robot can POUR *from* it while holding it
#       receptacle - something can be POURed *into* it
#   fragile:     default fragility (a scene object may override it)
#   has_front:   the object's local +x axis is a meaningful front (where one sits,
#                what a screen faces, where a door opens); people-aware goals use it
#   collides:    false for fixtures set in a wall (windows, doors): drawn and groundable,
#                but the wall already blocks the robot there (default true)
#   disposal:    true if what is put in it is thrown away (a trash can): "put it inside"
#                never means it (default false)
#   name:        the canonical English noun (the seed lexicon knows only this word)
categories:
  # --- furniture -------------------------------------------------------------
  sofa:          {kind: furniture, affordances: [surface], has_front: true,  name: sofa}
  armchair:      {kind: furniture, affordances: [surface], has_front: true,  name: armchair}
  chair:         {kind: furniture, affordances: [surface], has_front: true,  name: chair}
  coffee_table:  {kind: furniture, affordances: [surface], name: coffee table}
  dining_table:  {kind: furniture, affordances: [surface], name: dining table}
  side_table:    {kind: furniture, affordances: [surface], name: side table}
  desk:          {kind: furniture, affordances: [surface], has_front: true, name: desk}
  bed:           {kind: furniture, affordances: [surface], has_front: true, name: bed}
  nightstand:    {kind: furniture, affordances: [surface], has_front: true, name: nightstand}
  bookshelf:     {kind: furniture, affordances: [surface], has_front: true, name: bookshelf}
  wardrobe:      {kind: furniture, affordances: [container, openable], has_front: true, name: wardrobe}
  dresser:       {kind: furniture, affordances: [surface], has_front: true, name: dresser}
  tv_stand:      {kind: furniture, affordances: [surface], has_front: true, name: tv stand}
  counter:       {kind: furniture, affordances: [surface], has_front: true, name: counter}
  kitchen_island: {kind: furniture, affordances: [surface], name: island}
  cabinet:       {kind: furniture, affordances: [container, openable, surface], has_front: true, name: cabinet}
  sink:          {kind: furniture, affordances: [container, receptacle], has_front: true, name: sink}
  plant:         {kind: furniture, affordances: [receptacle], fragile: true, name: plant}
  window:        {kind: furniture, affordances: [], has_front: true, collides: false, name: window}
  door:          {kind: furniture, affordances: [], has_front: true, collides: false, name: door}
  trash_can:     {kind: furniture, affordances: [container], disposal: true, name: trash can}
  # --- appliances ------------------------------------------------------------
  tv:            {kind: appliance, affordances: [switchable], has_front: true, fragile: true, name: tv}
  lamp:          {kind: appliance, affordances: [switchable], fragile: true, name: lamp}
  fridge:        {kind: appliance, affordances: [container, openable], has_front: true, name: fridge}
  microwave:     {kind: appliance, affordances: [container, openable, switchable], has_front: true, name: microwave}
  stove:         {kind: appliance, affordances: [surface, switchable], has_front: true, name: stove}
  oven:          {kind: appliance, affordances: [container, openable, switchable], has_front: true, name: oven}
  dishwasher:    {kind: appliance, affordances: [container, openable], has_front: true, name: dishwasher}
  coffee_maker:  {kind: appliance, affordances: [switchable], has_front: true, name: coffee maker}
  # --- items (small; each sits on or in a support) ---------------------------
  mug:           {kind: item, affordances: [pickable, pourable, receptacle], fragile: true, name: mug}
  cup:           {kind: item, affordances: [pickable, pourable, receptacle], fragile: true, name: cup}
  glass:         {kind: item, affordances: [pickable, pourable, receptacle], fragile: true, name: glass}
  bottle:        {kind: item, affordances: [pickable, pourable], name: bottle}
  kettle:        {kind: item, affordances: [pickable, pourable, switchable], name: kettle}
  bowl:          {kind: item, affordances: [pickable, receptacle], fragile: true, name: bowl}
  plate:         {kind: item, affordances: [pickable], fragile: true, name: plate}
  pot:           {kind: item, affordances: [pickable, receptacle], name: pot}
  pan:           {kind: item, affordances: [pickable], name: pan}
  book:          {kind: item, affordances: [pickable], name: book}
  magazine:      {kind: item, affordances: [pickable], name: magazine}
  remote:        {kind: item, affordances: [pickable], name: remote}
  phone:         {kind: item, affordances: [pickable], fragile: true, name: phone}
  laptop:        {kind: item, affordances: [pickable, switchable], fragile: true, name: laptop}
  pillow:        {kind: item, affordances: [pickable], name: pillow}
  blanket:       {kind: item, affordances: [pickable], name: blanket}
  toy:           {kind: item, affordances: [pickable], name: toy}
  vase:          {kind: item, affordances: [pickable, receptacle], fragile: true, name: vase}
  apple:         {kind: item, affordances: [pickable], name: apple}
  banana:        {kind: item, affordances: [pickable], name: banana}
  milk:          {kind: item, affordances: [pickable, pourable], name: milk}
  keys:          {kind: item, affordances: [pickable], name: keys}
  towel:         {kind: item, affordances: [pickable], name: towel}
  basket:        {kind: item, affordances: [pickable, container], name: basket}
  box:           {kind: item, affordances: [pickable, container], name: box}
  clock:         {kind: item, affordances: [pickable], fragile: true, name: clock}
  watering_can:  {kind: item, affordances: [pickable, pourable], name: watering can}

# Attribute vocabulary. Scene objects may only use these values.
attributes:
  colour: [red, blue, green, yellow, white, black, grey, brown, orange, pink, purple, beige, silver]
  size: [small, medium, large]
  material: [ceramic, glass, metal, wood, fabric, plastic, paper, leather, steel]

# What a person can be doing (planning preferences depend on it).
activities: [watching_tv, reading, cooking, sleeping, working, eating, resting, talking]
postures: [standing, sitting, lying]
room_types: [living_room, bedroom, kitchen]
