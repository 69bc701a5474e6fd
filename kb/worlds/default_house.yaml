# The default house of semplan, after the paper's domestic environment.
#
# A world file has three parts:
#   house:     the layout, the same for the simulator and the robot's knowledge
#              (rooms as rectangles in metres, doors between touching rooms, furniture);
#   truth:     what is really in the house: the simulator builds it;
#   knowledge: what the robot believes at the start (beliefs) and what it was told
#              (assumptions). It differs from the truth on purpose: that is the open world.
# Ids are lower case names (^[a-z][a-z0-9_]*$). An object is "similar" unless it has a
# `label`: similar objects share their type as perception label and are told apart by
# place and size; an object with a label is specific and perception names it.
#
# Keys (kb/world.py checks them all and names the file and line of any problem):
#   name (default: the file name), speaker (a person in truth and in knowledge), seed (0)
#   A world for planning alone leaves out every room's x and y, the doors' at, the
#   furniture's at and size, and truth: `semplan plan` takes it, the simulator cannot.
#   kinds (none): {kind: parent} of the world's own kinds of things (pen: object,
#            fountain_pen: pen), each under a kind of object; other kinds are built in
#   house.rooms:     {id, x: [low, high], y: [low, high]}; rooms may touch, not overlap
#   house.doors:     {id, rooms: [r1, r2], at: [x, y] on their shared wall, open (true)}
#   house.furniture: {id, type, room, at: centre [x, y], size: [x, y, height],
#                     placement (true: things can be put on it)}; inside its room, not
#                     overlapping other furniture
#   robot:   {id (robot), room, near: furniture, grippers: [ids] (default [hand])};
#            room may be left out when near is given; knowledge.robot defaults to truth's
#   people:  {id, name, gender (female | male), room, near: furniture or person}
#   objects: {id, type, on: furniture with placement | held_by: person or robot,
#             at: [x, y] on that furniture, colour, size, owner: person, label,
#             graspable (true)}; in knowledge, leave out on/held_by if the place is unknown
#   knowledge.assumptions: {fact: [predicate, arg, ...], source: told | guessed |
#             history | goal}, every arg a known id (or a whole number)
name: default_house
speaker: jamie
seed: 7

house:
  rooms:
    - {id: study,         x: [0, 5],   y: [0, 5]}
    - {id: kitchen,       x: [5, 11],  y: [0, 5]}
    - {id: dining_room,   x: [11, 17], y: [0, 5]}
    - {id: living_room,   x: [0, 7],   y: [5, 11]}
    - {id: bedroom,       x: [7, 12],  y: [5, 11]}
    - {id: guest_bedroom, x: [12, 17], y: [5, 11]}
  doors:
    - {id: door_study_kitchen,    rooms: [study, kitchen],         at: [5.0, 2.5],  open: true}
    - {id: door_kitchen_dining,   rooms: [kitchen, dining_room],   at: [11.0, 2.5], open: true}
    - {id: door_study_living,     rooms: [study, living_room],     at: [2.5, 5.0],  open: true}
    - {id: door_kitchen_living,   rooms: [kitchen, living_room],   at: [6.0, 5.0],  open: true}
    - {id: door_living_bedroom,   rooms: [living_room, bedroom],   at: [7.0, 8.0],  open: true}
    - {id: door_bedroom_guest,    rooms: [bedroom, guest_bedroom], at: [12.0, 8.0], open: false}
    - {id: door_dining_guest,     rooms: [dining_room, guest_bedroom], at: [14.5, 5.0], open: true}
  furniture:
    # size: [length along x, width along y, height], at: centre [x, y]
    - {id: desk,          type: desk,      room: study,         at: [1.2, 0.6],   size: [1.4, 0.7, 0.75]}
    - {id: bookshelf,     type: bookshelf, room: study,         at: [0.3, 3.5],   size: [0.4, 1.2, 1.2]}
    - {id: kitchen_table, type: table,     room: kitchen,       at: [8.0, 2.8],   size: [1.2, 0.8, 0.75]}
    - {id: cupboard,      type: cupboard,  room: kitchen,       at: [10.5, 0.4],  size: [0.8, 0.5, 0.9]}
    - {id: fridge,        type: fridge,    room: kitchen,       at: [5.5, 0.45],  size: [0.7, 0.7, 1.0]}
    - {id: counter,       type: counter,   room: kitchen,       at: [7.8, 0.35],  size: [2.0, 0.6, 0.9]}
    - {id: dining_table,  type: table,     room: dining_room,   at: [14.0, 2.5],  size: [1.6, 0.9, 0.75]}
    - {id: living_table,  type: table,     room: living_room,   at: [3.5, 8.0],   size: [1.0, 0.6, 0.45]}
    - {id: sofa,          type: sofa,      room: living_room,   at: [3.5, 10.4],  size: [2.0, 0.8, 0.45]}
    - {id: bed,           type: bed,       room: bedroom,       at: [9.5, 9.8],   size: [1.6, 2.0, 0.5]}
    - {id: nightstand,    type: nightstand, room: bedroom,      at: [11.4, 10.6], size: [0.5, 0.4, 0.6]}
    - {id: guest_bed,     type: bed,       room: guest_bedroom, at: [15.0, 9.8],  size: [1.4, 2.0, 0.5]}
    - {id: wardrobe,      type: wardrobe,  room: guest_bedroom, at: [16.6, 6.0],  size: [0.6, 1.2, 1.8], placement: false}

truth:
  robot: {id: robot, room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male,   room: study,         near: desk}
    - {id: mary,  name: Mary,  gender: female, room: living_room,   near: sofa}
    - {id: james, name: James, gender: male,   room: kitchen,       near: counter}
    - {id: alex,  name: Alex,  gender: male,   room: bedroom,       near: bed}
    - {id: lisa,  name: Lisa,  gender: female, room: guest_bedroom, near: guest_bed}
  objects:
    # kitchen table (scenario 1: one cup, one bottle, one bowl, no coke)
    - {id: cup1,    type: cup,    on: kitchen_table, colour: white, size: medium}
    - {id: water1,  type: water,  on: kitchen_table, colour: blue,  size: medium}
    - {id: bowl1,   type: bowl,   on: kitchen_table, colour: white, size: medium}
    # cupboard (scenario 1: two cokes and one beer)
    - {id: coke1,   type: coke,   on: cupboard, colour: red,   size: small}
    - {id: coke2,   type: coke,   on: cupboard, colour: red,   size: small}
    - {id: beer1,   type: beer,   on: cupboard, colour: brown, size: medium}
    # counter and fridge
    - {id: apple1,  type: apple,  on: counter, colour: red,    size: small}
    - {id: apple2,  type: apple,  on: counter, colour: red,    size: medium}
    - {id: apple3,  type: apple,  on: counter, colour: green,  size: small}
    - {id: orange1, type: orange, on: counter, colour: orange, size: small}
    - {id: pepsi1,  type: pepsi,  on: fridge,  colour: blue,   size: small}
    - {id: water2,  type: water,  on: fridge,  colour: blue,   size: big}
    - {id: orange2, type: orange, on: fridge,  colour: orange, size: medium}
    # dining table
    - {id: cup2,    type: cup,    on: dining_table, colour: red,   size: big}
    - {id: bowl2,   type: bowl,   on: dining_table, colour: blue,  size: big}
    # study
    - {id: book1,   type: book,   on: bookshelf, colour: blue, size: medium}
    - {id: book2,   type: book,   on: bookshelf, colour: red,  size: big}
    - {id: marys_book, type: book, on: desk, colour: green, size: small, owner: mary, label: marys_book}
    # bedroom and living room
    - {id: alex_cup, type: cup,   on: nightstand, colour: green, size: small, owner: alex, label: alex_cup}
    - {id: remote1, type: remote, on: sofa,       colour: black, size: small}

knowledge:
  robot: {room: study, near: desk}
  people:
    # Jamie is the speaker, next to the robot; the robot knows Mary, James and Alex by
    # name but not where they are now. Lisa is a stranger to it.
    - {id: jamie, name: Jamie, gender: male,   room: study, near: desk}
    - {id: mary,  name: Mary,  gender: female}
    - {id: james, name: James, gender: male}
    - {id: alex,  name: Alex,  gender: male}
  objects:
    - {id: book1, type: book, on: bookshelf, colour: blue, size: medium}
    - {id: book2, type: book, on: bookshelf, colour: red,  size: big}
    - {id: marys_book, type: book, on: desk, colour: green, size: small, owner: mary, label: marys_book}
  assumptions:
    # told earlier: Mary is usually on the sofa, Alex in his bedroom
    - {fact: [isNear, mary, sofa], source: told}
    - {fact: [inRoom, alex, bedroom], source: told}
