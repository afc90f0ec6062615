# Terrain example: the validation vehicle (expedition-dolly.yaml, after
# Funk's Table 1) rolling off a road shoulder and down an 8 ft embankment.
#
# The ground is level to x = 30 ft, falls 8 ft over the next 32 ft (a 1:4
# slope, 14 deg), and is level again at -8 ft: the vehicle's CG follows it
# (z_cg = z_g(x_cg) + r, vertical velocity v_cg z_g'). An occupant thrown
# from the slope flies longer than on flat ground and lands lower; its
# slide follows the ground. The rest positions are illustrative.
title: Terrain example - rollover down an embankment (Expedition, 1L and 2R)
analyst: ejreport examples
date: 2007-04-16
units: us
gravity: 32.2 ft/s^2

vehicle:
  roll_distance: 106 ft
  rolls: 4
  drag_factor: [0.3, 0.5]

terrain:
  - {x: 0 ft, z: 0 ft}
  - {x: 30 ft, z: 0 ft}
  - {x: 62 ft, z: -8 ft}
  - {x: 400 ft, z: -8 ft}

occupants:
  - id: 1L
    side: leading
    launch_radius: [48 in, 54 in]
    slide_friction: [0.5, 0.7]
    rest_position: 205 ft

  - id: 2R
    side: trailing
    launch_radius: [41 in, 47 in]
    slide_friction: [0.5, 0.7]
    rest_position: 150 ft
