name: an apple each, then an orange for James
description: >-
  "Can I have a couple of apples" / "one for me and one for James actually" shares
  the two apples out, one a person; "make James's an orange" then changes only
  James's part. Before, the shares were read as one correction (James got the only
  apple) and "make James's ..." was refused as a verb the robot cannot do.
world: default
turns:
  - user: Can I have a couple of apples
    robot: "(?i)bring you 2 apples"
  - user: one for me and one for James actually
    after_steps: 1
    robot: "(?i)bring you an apple and bring James an apple"
  - user: hmm, make James's an orange
    after_steps: 1
    robot: "(?i)bring you an apple and bring James an orange"
expect:
  held: [{by: jamie, type: apple}, {by: james, type: orange}]
  outcome: reached
