name: impossible tasks explained
description: >
  A word the robot does not know where a place should be, and a request no robot
  could do, get a clear reply; nothing runs.
turns:
  - user: bring me a coke from the blorp
    robot: "(?i)I don't know what 'blorp' is"
  - user: put the sofa in the cup
    robot: "(?i)(can't|cannot|not able|unable)"
expect:
  outcome: none
