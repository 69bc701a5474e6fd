name: Mary has the only pepsi
description: >
  Jamie has the robot give the pepsi from the fridge to Mary. Then he asks for a pepsi
  for himself. The robot handed Mary the only pepsi in the house, so a person expects it
  to say that Mary has it, not to search every room for another one.
world: default
events: []
turns:
  - user: give the pepsi to Mary
  - user: bring me a pepsi
expect:
  held: [{by: mary, type: pepsi}]
  said: ["(?i)mary"]
  not_said: ["_|[a-z]\\d|\\w\\("]
