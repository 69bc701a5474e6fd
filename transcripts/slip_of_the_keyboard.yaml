name: a slip of the keyboard, and something to drink
description: >-
  "nighstand" is one letter from the nightstand: the robot reads it so and says so,
  then takes Mary's book from the desk to the nightstand. "Something to drink" is any
  drink; asked where to look, the user says the kitchen.
turns:
  - user: put Mary's book on the nighstand
    robot: "(?i)I read 'nighstand' as 'nightstand'"
  - user: bring me something to drink
    robot: "(?i)where should I look for a drink"
  - user: in the kitchen
expect:
  placed: [{type: book, on: nightstand}]
  held: [{by: jamie, type: drink}]
  actions: ["putdown(marys_book, nightstand, _)", "give(_, jamie, _)"]
  outcome: reached
