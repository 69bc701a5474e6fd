name: impossible tasks explained
description: Unknown things and impossible requests get a clear reply; nothing runs.
turns:
  - user: bring me a unicorn
    robot: "(?i)unicorn"
  - user: put the sofa in the cup
    robot: "(?i)(can't|cannot|not able|unable)"
expect:
  outcome: none
