name: pronouns across turns
description: '"her" in the second turn is Mary, found in the first; "it" is the apple.'
turns:
  - user: find Mary
  - user: take an apple from the counter and give it to her
expect:
  held: [{by: mary, type: apple}]
  actions: ["findPerson(mary, _)", "pickup(_, counter, _)", "give(_, mary, _)"]
  outcome: reached
