name: actually a different count
description: >-
  "actually one" after "bring me two apples" changes the count of the task just
  planned; thanks get a friendly answer and leave the task as it is.
turns:
  - user: bring me two apples
    robot: "(?i)bring you 2 apples"
  - user: actually one
    robot: "(?i)bring you an apple"
  - user: thanks
    robot: "(?i)you're welcome"
expect:
  held: [{by: jamie, type: apple, count: 1}]
  outcome: reached
