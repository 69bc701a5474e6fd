# Two rooms and a closed door between them: the robot must open it.
name: closed_door
speaker: jamie
seed: 3
house:
  rooms:
    - {id: study,   x: [0, 5],  y: [0, 5]}
    - {id: kitchen, x: [5, 10], y: [0, 5]}
  doors:
    - {id: door_study_kitchen, rooms: [study, kitchen], at: [5.0, 2.5], open: false}
  furniture:
    - {id: desk,          type: desk,  room: study,   at: [1.2, 0.6], size: [1.4, 0.7, 0.75]}
    - {id: kitchen_table, type: table, room: kitchen, at: [7.5, 2.5], size: [1.2, 0.8, 0.75]}
truth:
  robot: {id: robot, room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}
  objects:
    - {id: coke1, type: coke, on: kitchen_table, colour: red, size: small}
knowledge:
  robot: {room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}
  objects:
    - {id: coke1, type: coke, on: kitchen_table, colour: red, size: small}
