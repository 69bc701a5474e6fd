name: a thing never heard of, searched for and reported
description: >
  Jamie asks for a unicorn. The robot has no such word: it says so, takes it for a
  thing like any other (the open world), and looks for one place after another. There
  is none in the house: it comes back to Jamie and reports every place it looked and
  what it holds.
turns:
  - user: bring me a unicorn
    robot: "(?i)haven't heard of a unicorn"
expect:
  said: ["(?i)no unicorn where I looked: I searched the desk, .* and the guest bed"]
  robot: {near: jamie, holding: []}
  outcome: failed
