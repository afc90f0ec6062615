# Evidence example: a curving path and the direction of ejection.
#
# The vehicle is the 1998 Ford Expedition of the validation case
# (expedition-dolly.yaml, after Funk's Table 1), but here it yawed 25 deg to
# the left while rolling: its CG follows a constant-curvature arc, heading
# 25 deg * s / 106 ft at arc length s, and comes to rest at about
# (102.7 ft, 22.8 ft). Rest positions are given in plan (x along the initial
# heading, y to its left). "If the rolling vehicle followed a curving path,
# the possible points of ejection can be narrowed down by analyzing the
# expected direction of ejection at various points in the roll sequence in
# relation to the final rest position of the occupant": the occupant leaves
# along the vehicle's heading at ejection, and a candidate is excluded when
# the direction from the CG at ejection to the rest position is more than
# direction_tolerance off that line of travel.
title: Evidence example - curving path (Expedition, 1L and 3L)
analyst: ejreport examples
date: 2007-04-16
units: us
gravity: 32.2 ft/s^2

vehicle:
  roll_distance: 106 ft
  rolls: 4
  drag_factor: [0.3, 0.5]
  heading_change: 25 deg           # positive: turning left

evidence:
  direction_tolerance: 10 deg      # the default, written out

occupants:
  - id: 1L
    side: leading                  # portal angle 130 deg (roof rail)
    launch_radius: [48 in, 54 in]
    slide_friction: [0.5, 0.7]
    # Far ahead and to the left. Ejections during the first roll (roll 0.6
    # to 1.0, heading 7 to 9 deg) leave 10.8 to 12.6 deg to the right of the
    # direction to it and are excluded; later ones (rolls 1.6 to 2.9,
    # heading 13 to 20 deg) are within 8 deg of it and are kept.
    rest_position: {x: 175 ft, y: 53 ft}

  - id: 3L
    side: leading
    launch_radius: [48 in, 54 in]
    slide_friction: [0.5, 0.7]
    # On the vehicle's path, short of its rest: every candidate is flagged as
    # a possible run-over. In two high-drag corners the model also finds
    # ejections near roll 3.45 that end about 6 ft *behind* the CG at
    # ejection; they leave backwards along the heading and point at the rest
    # position within 4 deg.
    rest_position: {x: 88 ft, y: 16 ft}
