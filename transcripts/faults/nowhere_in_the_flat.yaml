name: a thing that exists nowhere
description: >
  There is no banana in the flat. The robot looks at every place a banana could be,
  comes back to Jamie and names each place it searched.
world: worlds/flat.yaml
turns:
  - user: bring me a banana
    robot: "(?i)where"
  - user: I don't know
expect:
  no_actions: ["pickup(_, _, _)"]
  robot: {room: study, near: jamie, holding: []}
  report: ["(?i)no banana", "(?i)counter", "(?i)kitchen table", "(?i)my hand is empty"]
  outcome: failed
