"""The simulated robot and house in pybullet (issue 4).

- ``sim.robot.SimRobot``: the kb.robot.Robot protocol; the physics runs in a child
  process by default (``host="thread"`` keeps it in a worker thread).
- ``sim.engine.Sim``: one physics connection, the house, the robot and the clock;
  ``execute(step)`` runs one plan action (paper Table III) in the calling thread,
  with the skill it was handed for it (``sim.skills.SKILLS``; ``sim.skill_api`` says
  what a skill is, so the engine never imports the skills).
- ``sim.script``: scripted changes and faults as data (``load_script``).
- ``sim.scene``: plain data for viewers (chatbot/telemetry logs it to rerun).
- ``sim.tour``: a tour of the house and steps written as text (`semplan sim`).

Only the truth part of a world is built; the knowledge part is the KB's business.
"""
