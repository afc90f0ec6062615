# Evidence example: obstacles along the path of the ejected occupants.
#
# The vehicle is the 1998 Ford Expedition of the validation case
# (expedition-dolly.yaml, after Funk's Table 1); the occupants are seated like
# the test's 1L and 2R. Two obstacles stand beyond the vehicle's rest position
# (106 ft), across the direction of travel. Positions are along the x axis of
# the paper's Figure 1 (from the roll initiation point), heights above ground.
# "Occasionally, obstacles in the path of a possible ejection trajectory may
# be used to exclude that ejection scenario as a possibility": a candidate is
# excluded when its airborne path is at or below an obstacle's height anywhere
# over the obstacle, or when its slide from landing to rest crosses one.
title: Evidence example - obstacles (Expedition, 1L and 2R)
analyst: ejreport examples
date: 2007-04-16
units: us
gravity: 32.2 ft/s^2

vehicle:
  roll_distance: 106 ft
  rolls: 4
  drag_factor: [0.3, 0.5]

evidence:
  # min_roll is not given: the default quarter-turn cutoff of 0.25 rolls applies.
  obstacles:
    # An intact wire fence between 1L's landing area and its rest position:
    # 1L cannot have slid through it, so 1L must have flown over it.
    - {name: wire fence, from: 150 ft, to: 151 ft, height: 5 ft}
    # A drainage headwall, undamaged and without transfers.
    - {name: concrete headwall, from: 118 ft, to: 120 ft, height: 4 ft}
  glazing:
    # The driver's window was down: open from the start, excludes nothing.
    - {portal: left front window, opened_at: open}

occupants:
  - id: 1L
    side: leading                  # portal angle 130 deg (roof rail)
    portal: left front window
    launch_radius: [48 in, 54 in]
    slide_friction: [0.5, 0.7]
    rest_position: 191 ft

  - id: 2R
    side: trailing                 # portal angle 35 deg (beltline)
    # No glazing evidence for this portal: treated as open, with a note.
    portal: right rear window
    launch_radius: [41 in, 47 in]
    slide_friction: [0.5, 0.7]
    rest_position: 142 ft
