name: put an object on a piece of furniture
description: '"put" ends with the object placed, not held.'
turns:
  - user: put the red book on the desk
expect:
  placed: [{type: book, on: desk, count: 2}]
  actions: ["pickup(_, bookshelf, _)", "putdown(_, desk, _)"]
  outcome: reached
