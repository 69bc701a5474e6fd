name: a hand-over beside the cupboard sweeps nothing off it
description: >
  James stands at the counter, next to the cupboard with the two cokes and the beer.
  The robot brings him the beer; its arm turns folded up over its base before it
  reaches out to him, so the cokes stay on the cupboard. Asked then for a coke for
  Mary, it takes one from the cupboard at once, searching nowhere else.
turns:
  - user: give James the beer from the cupboard
  - user: now bring Mary a coke
expect:
  actions: ["pickup(_, cupboard, _)", "give(_, james, _)", "pickup(_, cupboard, _)", "give(_, mary, _)"]
  no_actions: ["findObj(_, dining_table)", "findObj(_, fridge)", "findObj(_, counter)"]
  held: [{by: james, type: beer}, {by: mary, type: coke, colour: red}]
  placed: [{type: coke, on: cupboard}]
  outcome: reached
