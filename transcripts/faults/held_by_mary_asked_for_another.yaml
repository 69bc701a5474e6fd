name: another one of a thing someone holds, looked for where the person says
description: >
  Mary gets the only coke the robot knows of; then Jamie asks for a coke. The robot
  knows of no other, so it says Mary has the only one it knows of instead of searching
  the flat, and asks where to look. Jamie asks again for a coke from the kitchen: there
  may be another there, so the robot looks, saying first that the coke it knows of is
  with Mary; when neither the kitchen nor any other place has one it comes back to
  Jamie and says so again.
world: worlds/flat.yaml
turns:
  - user: bring Mary the coke
  - user: bring me a coke
    robot: "(?i)^Mary has the only coke I know of\\b.*say where to look"
  - user: then get me a coke from the kitchen
    robot: "(?i)the coke I know of is with Mary"
expect:
  held: [{by: mary, type: coke}]
  robot: {room: study, near: jamie, holding: []}
  said_once: ["(?i)^OK, I will bring you a coke from the kitchen\\. The coke I know of is with Mary\\."]
  report: ["(?i)no coke", "(?i)kitchen", "(?i)the coke I know of is with Mary", "(?i)my hand is empty"]
  outcome: failed
