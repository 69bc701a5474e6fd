name: a kind of thing the world declares
description: >
  The house declares towels, a kind semplan has not built in. The robot knows no
  towel, assumes one where such a thing may be, finds the blue towel on the shelf and
  brings it to Jamie: the parser, the planner, the simulator and perception all take
  the world's own kind.
world: worlds/towel_house.yaml
turns:
  - user: bring me a towel
    robot: "(?i)I don't know where a towel is"
expect:
  held: [{by: jamie, type: towel}]
  actions: ["pickup(_, shelf, _)", "give(_, jamie, _)"]
  outcome: reached
