# Two rooms. Coming into the kitchen the robot faces the counter, close enough to see
# all of its top; the fridge is in the far corner.
name: counter_by_the_door
speaker: jamie
seed: 5
house:
  rooms:
    - {id: study,   x: [0, 5],  y: [0, 5]}
    - {id: kitchen, x: [5, 10], y: [0, 5]}
  doors:
    - {id: door_study_kitchen, rooms: [study, kitchen], at: [5.0, 2.5], open: true}
  furniture:
    - {id: desk,    type: desk,    room: study,   at: [1.2, 0.6], size: [1.4, 0.7, 0.75]}
    - {id: counter, type: counter, room: kitchen, at: [7.2, 1.9], size: [0.8, 0.5, 0.9]}
    - {id: fridge,  type: fridge,  room: kitchen, at: [9.4, 4.5], size: [0.7, 0.7, 1.0]}
truth:
  robot: {id: robot, room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}
  objects:
    - {id: pepsi1, type: pepsi, on: fridge, colour: blue, size: small}
knowledge:
  robot: {room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}
