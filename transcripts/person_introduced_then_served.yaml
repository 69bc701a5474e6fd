name: a person introduced in the dialogue, then served
description: >
  The robot has never met Lisa. The user says who she is and where; she becomes a
  person of the KB by her name ("lisa", as the house and perception know her), so
  "bring her a book" plans to her and runs in the house.
turns:
  - user: Lisa is my sister. She's in the guest room.
    robot: "(?i)remember.*lisa.*guest bedroom"
  - user: bring her the blue book
expect:
  held: [{by: lisa, type: book}]
  actions: ["pickup(_, bookshelf, _)", "moveIn(guest_bedroom, _, _)", "give(_, lisa, _)"]
  outcome: reached
