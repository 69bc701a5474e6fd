name: one of them to someone else
description: >-
  "Take two oranges to Mary." then "actually give one of them to Alex": "them" are
  the oranges asked for, and one of the two goes to Alex, so Mary gets one and Alex
  one. Before, the line was read as a new command and both went to Alex.
world: default
turns:
  - user: Take two oranges to Mary.
    robot: "(?i)bring Mary 2 oranges"
  - user: actually give one of them to Alex
    after_steps: 1
    robot: "(?i)bring Mary an orange and bring Alex an orange"
expect:
  held: [{by: mary, type: orange}, {by: alex, type: orange}]
  outcome: reached
