# Evidence example: glazing, quarter-turn cutoff, forward release, injury
# constraints and launch direction.
#
# The vehicle is the 1998 Ford Expedition of the validation case
# (expedition-dolly.yaml, after Funk's Table 1); the two occupants are seated
# like the test's 1R and 3R. The evidence is hypothetical but of the kind the
# paper's Discussion lists: it is here to show how each rule narrows the
# candidates the model alone predicts. `ejreport solve` lists every candidate
# with its verdict and the reasons.
title: Evidence example - glazing and injuries (Expedition, 1R and 3R)
analyst: ejreport examples
date: 2007-04-16
units: us
gravity: 32.2 ft/s^2

vehicle:
  roll_distance: 106 ft
  rolls: 4
  drag_factor: [0.3, 0.5]

evidence:
  # "The model often predicts possible ejections before the vehicle has even
  # rolled one quarter turn. These possibilities can usually be excluded."
  # 0.25 rolls is the default; it is written out here for the reader.
  min_roll: 0.25
  # Scene photographs: the right front window's laminated glass was still in
  # place in the frames up to 0.6 rolls; the right rear window was broken out
  # by ground contact 0.5 s after roll initiation. An ejection through a
  # portal before its glazing opened is excluded.
  glazing:
    - {portal: right front window, opened_at: 0.6 rolls}
    - {portal: right rear window, opened_at: 0.5 s}
  # In the test every ejection had a forward tangential velocity (release
  # angle theta + phi between 0 and 180 deg); assume the same here and
  # exclude backward releases.
  forward_release_only: true

occupants:
  - id: 1R
    side: trailing                 # portal angle 35 deg (beltline)
    portal: right front window
    launch_radius: [41 in, 47 in]
    slide_friction: [0.5, 0.7]
    rest_position: 143 ft
    # Witness marks on the upper door frame: the occupant went out over the
    # sill, with an upward launch.
    launch: up
    constraints:
      - quantity: max_height
        max: 20 ft
        because: "injuries are not consistent with a fall from more than 20 ft"

  - id: 3R
    side: trailing
    portal: right rear window
    launch_radius: [41 in, 47 in]
    slide_friction: [0.5, 0.7]
    # Short of the vehicle's rest (106 ft): every candidate is flagged as a
    # possible run-over, as happened to 3R in the test.
    rest_position: 66 ft
    constraints:
      - quantity: landing_speed
        min: 20 mph
        because: "pelvic fracture and a detached arm indicate a severe landing"
