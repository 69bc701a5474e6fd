name: the other book on the shelf
description: >-
  "No, the other one on the shelf" after "bring me the blue book" means the other book
  the robot knows on the bookshelf: it brings the red book instead, and each book keeps
  its own colour in the KB though one was seen in Jamie's hands (issue 11, issue 14).
turns:
  - user: bring me the blue book
    robot: "(?i)bring you the blue book"
  - user: no, the other one on the shelf
    after_steps: 1
    robot: "(?i)OK, I will bring you the red book"
expect:
  held: [{by: jamie, type: book}]
  outcome: reached
