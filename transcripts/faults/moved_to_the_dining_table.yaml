name: a thing moved while the robot comes for it
description: >
  The beer is moved from the cupboard to the dining table as the robot arrives. The
  cupboard holds no beer; the robot searches on and finds it next door.
events:
  - {when: {arrive: cupboard}, do: move, object: beer1, to: dining_table}
turns:
  - user: bring me the beer from the cupboard
expect:
  actions: ["moveTo(cupboard, kitchen)", "pickup(_, dining_table, _)", "give(_, jamie, _)"]
  held: [{by: jamie, type: beer}]
  robot: {near: jamie, holding: []}
  outcome: reached
