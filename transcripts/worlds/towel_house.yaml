# Two rooms and a kind of thing the built-in kinds do not have: towels.
name: towel_house
speaker: jamie
seed: 3
kinds: {towel: object}
house:
  rooms:
    - {id: study,    x: [0, 5],  y: [0, 5]}
    - {id: bathroom, x: [5, 10], y: [0, 5]}
  doors:
    - {id: door_study_bathroom, rooms: [study, bathroom], at: [5.0, 2.5], open: true}
  furniture:
    - {id: desk,  type: desk,  room: study,    at: [1.2, 0.6], size: [1.4, 0.7, 0.75]}
    - {id: shelf, type: shelf, room: bathroom, at: [7.5, 2.5], size: [1.0, 0.4, 1.2]}
truth:
  robot: {id: robot, room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}
  objects:
    - {id: towel1, type: towel, on: shelf, colour: blue, size: medium}
knowledge:
  robot: {room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}
