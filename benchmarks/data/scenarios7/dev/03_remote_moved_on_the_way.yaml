name: the remote is moved while the robot comes for it
description: >
  Jamie asks for the remote, which is on the sofa. Just as the robot reaches the sofa,
  someone puts the remote on the living room table. The robot should notice it is not
  on the sofa any more, find it on the table nearby and bring it to Jamie.
world: default
events:
  - {when: {arrive: sofa}, do: move, object: remote1, to: living_table}
turns:
  - user: bring me the remote
expect:
  held: [{by: jamie, type: remote}]
  robot: {near: jamie, holding: []}
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
