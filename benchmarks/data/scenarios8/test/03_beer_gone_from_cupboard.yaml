name: told where the beer is, but it is gone when the robot gets there
description: >
  Jamie asks for a beer and, while the robot is on its way, tells it the beer is in the
  cupboard. Just as the robot reaches the cupboard, the only beer is taken out of the house.
  With no beer left anywhere, it fails, comes back to Jamie and says it could not find a
  beer. Jamie then asks for a coke, which sits in the same cupboard.
world: default
events:
  - {when: {arrive: cupboard}, do: remove, object: beer1}
turns:
  - user: bring me a beer
  - user: the beer is in the cupboard
    after_steps: 1
  - user: never mind, bring me a coke then
expect:
  held: [{by: jamie, type: coke}]
  robot: {near: jamie, holding: []}
  said:
    - "(?i)beer"
    - "(?i)couldn't|could not|can't find|cannot find|didn't find|did not find|not find|no beer|gone|wasn't there|was not there|not there"
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
