name: the only pepsi is taken, and the kitchen door is blocked
description: >
  Jamie asks for a pepsi. The study-kitchen door is blocked, so the robot has to go round
  through the living room; when it gets into the kitchen the only pepsi has just been
  taken out of the house. It should fail, come back to Jamie the long way, and say it
  found no pepsi and where it looked.
world: default
events:
  - {do: block, door: door_study_kitchen}
  - {when: {arrive: kitchen}, do: remove, object: pepsi1}
turns:
  - user: bring me a pepsi
expect:
  robot: {near: jamie, holding: []}
  report: ["(?i)pepsi", "(?i)fridge|kitchen"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: failed
