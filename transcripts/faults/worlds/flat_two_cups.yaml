# The small flat (flat.yaml) with two cups alike but for their colour. The robot last
# saw the red one on the kitchen table; it has been moved to the living-room table,
# and a blue cup of the same size stands where it was.
name: flat_two_cups
speaker: jamie
seed: 5
house:
  rooms:
    - {id: study,       x: [0, 5],  y: [0, 5]}
    - {id: kitchen,     x: [5, 10], y: [0, 5]}
    - {id: living_room, x: [0, 5],  y: [5, 10]}
  doors:
    - {id: door_study_kitchen, rooms: [study, kitchen],     at: [5.0, 2.5], open: true}
    - {id: door_study_living,  rooms: [study, living_room], at: [2.5, 5.0], open: true}
  furniture:
    - {id: desk,          type: desk,    room: study,       at: [1.2, 0.6], size: [1.4, 0.7, 0.75]}
    - {id: kitchen_table, type: table,   room: kitchen,     at: [7.5, 2.8], size: [1.2, 0.8, 0.75]}
    - {id: counter,       type: counter, room: kitchen,     at: [7.8, 0.35], size: [2.0, 0.6, 0.9]}
    - {id: living_table,  type: table,   room: living_room, at: [2.5, 7.5], size: [1.0, 0.6, 0.45]}
    - {id: sofa,          type: sofa,    room: living_room, at: [2.5, 9.4], size: [2.0, 0.8, 0.45]}
truth:
  robot: {id: robot, room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male,   room: study,       near: desk}
    - {id: mary,  name: Mary,  gender: female, room: living_room, near: sofa}
  objects:
    - {id: coke1,  type: coke,  on: kitchen_table, colour: red,   size: small}
    - {id: apple1, type: apple, on: counter,       colour: green, size: small}
    - {id: cup2,   type: cup,   on: living_table,  colour: red,   size: medium}
    - {id: cup3,   type: cup,   on: kitchen_table, colour: blue,  size: medium}
knowledge:
  robot: {room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male,   room: study, near: desk}
    - {id: mary,  name: Mary,  gender: female}
  objects:
    - {id: coke1, type: coke, on: kitchen_table, colour: red, size: small}
    - {id: cup2,  type: cup,  on: kitchen_table, colour: red, size: medium}
  assumptions:
    - {fact: [isNear, mary, sofa], source: told}
