name: and-then adds to the task, it does not replace it
description: >
  Jamie asks for a pepsi (known nowhere: searched for at once). Once it is brought,
  "and then go to the bedroom" is more of the same task, not an answer to anything
  and not a new task that drops the first: the pepsi is already Jamie's, so the
  robot says and does only what is left and goes to the bedroom (there is one pepsi
  in the house; fetching it again would fail).
world: default
turns:
  - user: bring me a pepsi
    robot: "(?i)I don't know where a pepsi is; I'll look"
  - user: and then go to the bedroom
    robot: '^OK, I will go to the bedroom\.'
expect:
  held: [{by: jamie, type: pepsi}]
  robot: {room: bedroom}
  actions: ["give(_, jamie, _)", "moveIn(bedroom, _, _)"]
  outcome: reached
