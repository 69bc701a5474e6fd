name: every door into the bedroom blocked
description: >
  Both doors into the bedroom are blocked: from the living room and from the guest
  bedroom. Asked to give Alex (in his bedroom) the orange from the counter, the robot
  fetches it, finds the first door blocked, goes round through the dining room and the
  guest bedroom, finds that door blocked too, and comes back to Jamie the way it came
  (never through a door it found blocked) to say it could not get into the bedroom,
  with the orange still in its hand. It never says it found no orange.
events:
  - {do: block, door: door_living_bedroom}
  - {do: block, door: door_bedroom_guest}
turns:
  - user: give Alex the orange from the counter
expect:
  actions: ["pickup(_, counter, _)", "moveIn(bedroom, living_room, door_living_bedroom)", "moveIn(bedroom, guest_bedroom, door_bedroom_guest)", "moveIn(dining_room, guest_bedroom, door_dining_guest)", "moveTo(jamie, study)"]
  no_actions: ["give(_, alex, _)"]
  said_once: ["(?i)door between the bedroom and the guest bedroom is blocked"]
  robot: {room: study, near: jamie, holding: [orange]}
  report: ["(?i)^I could not get into the bedroom to bring the orange to Alex: every door into it is blocked", "(?i)I still have the \\w* ?orange"]
  not_said: ["(?i)no orange", "(?i)could not come back"]
  outcome: failed
