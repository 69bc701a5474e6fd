name: both study doors blocked, then a book from the study
description: >
  Both doorways out of the study are blocked. Asked for an apple, the robot cannot leave
  the study, so it fails, stays with Jamie and says the way is blocked. Jamie then asks for
  the blue book on the bookshelf in the study, which it can reach and bring.
world: default
events:
  - {do: block, door: door_study_kitchen}
  - {do: block, door: door_study_living}
turns:
  - user: bring me an apple
  - user: then bring me the blue book
expect:
  held: [{by: jamie, type: book, colour: blue}]
  robot: {room: study, near: jamie, holding: []}
  said: ["(?i)blocked|in the way|obstruct|can't get|cannot get|couldn't get|could not get|no way"]
  not_said: ["_|[a-z]\\d|\\w\\("]
  outcome: reached
