name: no pepsi anywhere, then a coke
description: >
  Someone has taken the only pepsi out of the house before Jamie asks for one. The robot
  searches the likely places, finds none, comes back to Jamie and says it could not find a
  pepsi and where it looked. Jamie then settles for a coke, which it brings.
world: default
events:
  - {do: remove, object: pepsi1}
turns:
  - user: bring me a pepsi
  - user: ok, then bring me a coke
expect:
  held: [{by: jamie, type: coke}]
  robot: {near: jamie, holding: []}
  said:
    - "(?i)pepsi"
    - "(?i)couldn't|could not|can't find|cannot find|didn't find|did not find|no pepsi|not find"
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
