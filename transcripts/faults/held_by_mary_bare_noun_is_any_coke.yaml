name: a bare noun asks for any one of a thing someone holds the only known one of
description: >
  Mary gets the only coke the robot knows of; then Jamie says "bring me coke", with no
  article. A bare noun is indefinite, as "a coke" is: not that very coke but any. The
  robot knows of no coke but Mary's, so it says at once that Mary has the only one it
  knows of and asks where to look if there is another, and searches nowhere.
world: worlds/flat.yaml
turns:
  - user: bring Mary the coke
  - user: bring me coke
    robot: "(?i)^Mary has the only coke I know of, and I can't take things out of people's hands\\. If there is another, ask me again and say where to look"
expect:
  held: [{by: mary, type: coke}]
  no_actions: ["findObj(_, living_table)", "findObj(_, counter)", "findObj(_, desk)", "give(_, jamie, _)"]
  not_said: ["(?i)I'll look", "(?i)^Mary has the coke\\b"]
  outcome: reached
