name: Mary has left, so her book goes on the living table
description: >
  Jamie asks the robot to give Mary her book from the desk, but Mary has left the house.
  The robot looks for her, comes back and says it could not find Mary. Jamie then asks it
  to put Mary's book on the living room table instead, and it does.
world: default
events:
  - {when: {step: 1}, do: remove, object: mary}
turns:
  - user: give Mary her book
  - user: then put her book on the living room table
expect:
  placed: [{type: book, colour: green, on: living_table}]
  robot: {holding: []}
  said:
    - "(?i)mary"
    - "(?i)couldn't|could not|can't find|cannot find|didn't find|did not find|not find|no sign|nowhere"
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
