name: another one of a thing someone holds
description: >
  Mary gets the only coke the robot knows of; then Jamie asks for a coke. There may
  be another one, so the robot looks, but says first that the coke it knows of is with
  Mary; when no place has one it comes back to Jamie and says so again.
world: worlds/flat.yaml
turns:
  - user: bring Mary the coke
  - user: bring me a coke
    robot: "(?i)the coke I know of is with Mary; I'll look for another on the \\w+ table"
expect:
  held: [{by: mary, type: coke}]
  robot: {room: study, near: jamie, holding: []}
  said_once: ["(?i)the coke I know of is with Mary; I'll look for another"]
  report: ["(?i)no coke", "(?i)I searched", "(?i)the coke I know of is with Mary", "(?i)my hand is empty"]
  outcome: failed
