name: the beer is moved to the dining table
description: >
  Jamie asks for a beer. As the robot enters the kitchen, someone carries the only beer
  from the cupboard to the dining table. The robot should not stop at the empty cupboard;
  it should keep looking, find the beer on the dining table and bring it.
world: default
events:
  - {when: {arrive: kitchen}, do: move, object: beer1, to: dining_table}
turns:
  - user: bring me a beer
expect:
  held: [{by: jamie, type: beer}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
