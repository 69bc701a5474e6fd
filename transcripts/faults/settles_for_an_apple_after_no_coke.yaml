name: after a search that found nothing, the person settles for something else
description: >
  The coke the robot knows of on the kitchen table has been taken away. The robot looks
  at every place in the flat, comes back to Jamie and says there was no coke. "All
  right, then get me an apple" is the apple alone: Jamie heard why the coke could not be
  brought, so the robot does not search the flat for a coke a second time.
world: worlds/flat.yaml
events:
  - {do: remove, object: coke1}
turns:
  - user: bring me the coke
  - user: all right, then get me an apple
    robot: '^OK, I will bring you an apple\.$'
expect:
  held: [{by: jamie, type: apple}]
  robot: {room: study, near: jamie, holding: []}
  said_once: ["(?i)no coke"]
  no_actions: ["pickup(coke1, _, _)"]
  outcome: reached
