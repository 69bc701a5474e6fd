name: James has the only beer
description: >
  Jamie has the robot give the beer to James. Afterwards Jamie asks for a beer himself.
  There was only one beer in the house and the robot handed it to James itself, so a
  person expects it to say that James has the beer rather than search the house for
  another one.
world: default
events: []
turns:
  - user: give the beer to James
  - user: bring me a beer
expect:
  held: [{by: james, type: beer}]
  said: ["(?i)james"]
  not_said: ["_|[a-z]\\d|\\w\\("]
