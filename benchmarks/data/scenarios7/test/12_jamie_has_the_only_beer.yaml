name: Jamie already has the only beer
description: >
  Jamie has the robot bring him a beer (the only one in the house). Then he asks it to
  bring Mary a beer. The robot knows Jamie holds the only beer it has seen; it should say
  so rather than search the house, and Jamie keeps his beer.
world: default
events: []
turns:
  - user: bring me a beer
  - user: bring Mary a beer
expect:
  held: [{by: jamie, type: beer}]
  robot: {near: jamie, holding: []}
  report: ["(?i)you|jamie"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: failed
