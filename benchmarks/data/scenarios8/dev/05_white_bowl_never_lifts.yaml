name: the white bowl cannot be lifted, the blue one can
description: >
  Every grasp of the white bowl on the kitchen table slips. The robot should try again,
  give up, come back to Jamie empty-handed and say it could not pick up the white bowl.
  Jamie then asks for the blue bowl instead, which it brings from the dining table.
world: default
events:
  - {do: fail_grasp, object: bowl1, times: 20}
turns:
  - user: bring me the white bowl
  - user: then bring me the blue bowl instead
expect:
  held: [{by: jamie, type: bowl, colour: blue}]
  robot: {near: jamie, holding: []}
  said:
    - "(?i)bowl"
    - "(?i)couldn't|could not|can't|cannot|wasn't able|was not able|failed|unable"
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
