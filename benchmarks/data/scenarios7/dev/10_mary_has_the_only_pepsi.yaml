name: Mary has the only pepsi
description: >
  First Jamie has the robot bring Mary a pepsi (the only one, from the fridge). Then Jamie
  asks for a pepsi himself. The robot knows Mary holds the only one it has seen; it should
  say so instead of searching the house, and Mary keeps hers.
world: default
events: []
turns:
  - user: bring Mary a pepsi
  - user: bring me a pepsi
expect:
  held: [{by: mary, type: pepsi}]
  robot: {near: jamie, holding: []}
  report: ["(?i)mary|she|her"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: failed
