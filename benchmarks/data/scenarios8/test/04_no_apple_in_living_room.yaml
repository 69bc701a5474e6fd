name: no apple in the living room, then one from the kitchen
description: >
  Jamie asks for an apple from the living room. There is none there (the apples are on the
  kitchen counter), so after looking at the living room's furniture the robot comes back
  and says there is no apple in the living room, without bringing one from elsewhere.
  Jamie then asks for one from the kitchen, which it brings.
world: default
events: []
turns:
  - user: bring me an apple from the living room
  - user: then get me one from the kitchen
expect:
  held: [{by: jamie, type: apple}]
  robot: {near: jamie, holding: []}
  said:
    - "(?i)living room"
    - "(?i)couldn't|could not|can't find|cannot find|didn't find|did not find|not find|no apple|isn't|is not|there are no|there's no"
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
