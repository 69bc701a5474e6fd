name: a slip of the keyboard, and something to drink
description: >-
  "nighstand" is one letter from the nightstand: the robot reads it so and says so,
  then takes Mary's book from the desk to the nightstand. "Something to drink" is any
  drink; the robot says where it will look first, and the user says the kitchen.
turns:
  - user: put Mary's book on the nighstand
    robot: "(?i)I read 'nighstand' as 'nightstand'"
  - user: bring me something to drink
    robot: "(?i)I don't know where a drink is; I'll look"
  - user: in the kitchen
    after_steps: 1
    robot: "(?i)I'll look for a drink in the kitchen first"
expect:
  placed: [{type: book, on: nightstand}]
  held: [{by: jamie, type: drink}]
  actions: ["putdown(marys_book, nightstand, _)", "give(_, jamie, _)"]
  outcome: reached
