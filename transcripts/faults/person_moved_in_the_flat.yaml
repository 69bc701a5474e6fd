name: Mary moves to the kitchen in the flat
description: >
  Mary goes from the sofa to the kitchen counter while the robot gets her the coke.
  The robot finds she is not at the sofa, looks again and gives her the coke.
world: worlds/flat.yaml
events:
  - {when: {arrive: kitchen_table}, do: move, person: mary, to: counter}
turns:
  - user: give Mary the coke
expect:
  held: [{by: mary, type: coke}]
  robot: {room: kitchen, near: mary, holding: []}
  outcome: reached
