name: a correction of the recipient
description: >-
  "No, not James, Mary." said while the robot is on its way rewrites the running
  task: the beer goes to Mary, and James, taken back, gets nothing. The task is
  replanned from where the robot is, and the reply says which running task it
  leaves and names the task as it now is.
turns:
  - user: Bring James a beer.
    robot: "(?i)bring James a beer"
  - user: No, not James, Mary.
    after_steps: 1
    robot: "(?i)I'll leave what I was doing \\(bring James a beer\\) for this\\. OK, I will bring Mary a beer"
expect:
  held: [{by: mary, type: beer}]
  no_actions: ["give(_, james, _)"]
  outcome: reached
