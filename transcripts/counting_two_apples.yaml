name: counting goal, two apples
description: '"give Mary two apples" needs two apples in Mary''s hands.'
turns:
  - user: give Mary two apples from the counter
expect:
  held: [{by: mary, type: apple, count: 2}]
  outcome: reached
