name: a bare noun asks for another of a thing someone holds
description: >
  Mary gets the only coke the robot knows of; then Jamie says "bring me coke", with no
  article. A bare noun is indefinite, as "a coke" is: the robot says the coke it knows
  of is with Mary and looks for another, and when no place has one it comes back to
  Jamie and says so. Before, the bare noun was read as that very coke and refused.
world: worlds/flat.yaml
turns:
  - user: bring Mary the coke
  - user: bring me coke
    robot: "(?i)the coke I know of is with Mary; I'll look for another on the \\w+ table"
expect:
  held: [{by: mary, type: coke}]
  robot: {room: study, near: jamie, holding: []}
  not_said: ["(?i)can't take things out of people's hands"]
  report: ["(?i)no coke", "(?i)I searched", "(?i)the coke I know of is with Mary"]
  outcome: failed
