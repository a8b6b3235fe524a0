# semnav built-in world: a 30 m x 18 m office floor (format: docs/DATASET.md "World file").
# Ten rooms (801-810) lie north and south of a corridor ring 2 m wide; five rooms (811-815) fill the
# block the ring goes around, so the corridor is a loop. Units: metres; angles in degrees in *_deg.
# Objects: COCO class names, position = [x, y, z of the bottom face], size = [along yaw, across, up].
name: office
wall_height: 2.5
walls:
  - {points: [[0, 0], [30, 0], [30, 18], [0, 18]], closed: true, thickness: 0.2}
  - {points: [[0, 5], [30, 5]], thickness: 0.12}
  - {points: [[0, 13], [30, 13]], thickness: 0.12}
  - {points: [[2, 7], [28, 7], [28, 11], [2, 11]], closed: true, thickness: 0.12}
  - {points: [[6, 0], [6, 5]], thickness: 0.1}
  - {points: [[6, 13], [6, 18]], thickness: 0.1}
  - {points: [[12, 0], [12, 5]], thickness: 0.1}
  - {points: [[12, 13], [12, 18]], thickness: 0.1}
  - {points: [[18, 0], [18, 5]], thickness: 0.1}
  - {points: [[18, 13], [18, 18]], thickness: 0.1}
  - {points: [[24, 0], [24, 5]], thickness: 0.1}
  - {points: [[24, 13], [24, 18]], thickness: 0.1}
  - {points: [[7.2, 7], [7.2, 11]], thickness: 0.1}
  - {points: [[12.4, 7], [12.4, 11]], thickness: 0.1}
  - {points: [[17.6, 7], [17.6, 11]], thickness: 0.1}
  - {points: [[22.8, 7], [22.8, 11]], thickness: 0.1}
rooms:
  - {number: "801", name: "office 801", polygon: [[0, 0], [6, 0], [6, 5], [0, 5]]}
  - {number: "802", name: "lounge 802", polygon: [[6, 0], [12, 0], [12, 5], [6, 5]]}
  - {number: "803", name: "guest room 803", polygon: [[12, 0], [18, 0], [18, 5], [12, 5]]}
  - {number: "804", name: "kitchen 804", polygon: [[18, 0], [24, 0], [24, 5], [18, 5]]}
  - {number: "805", name: "office 805", polygon: [[24, 0], [30, 0], [30, 5], [24, 5]]}
  - {number: "806", name: "office 806", polygon: [[0, 13], [6, 13], [6, 18], [0, 18]]}
  - {number: "807", name: "guest room 807", polygon: [[6, 13], [12, 13], [12, 18], [6, 18]]}
  - {number: "808", name: "lounge 808", polygon: [[12, 13], [18, 13], [18, 18], [12, 18]]}
  - {number: "809", name: "kitchen 809", polygon: [[18, 13], [24, 13], [24, 18], [18, 18]]}
  - {number: "810", name: "office 810", polygon: [[24, 13], [30, 13], [30, 18], [24, 18]]}
  - {number: "811", name: "meeting room 811", polygon: [[2, 7], [7.2, 7], [7.2, 11], [2, 11]]}
  - {number: "812", name: "storage 812", polygon: [[7.2, 7], [12.4, 7], [12.4, 11], [7.2, 11]]}
  - {number: "813", name: "washroom 813", polygon: [[12.4, 7], [17.6, 7], [17.6, 11], [12.4, 11]]}
  - {number: "814", name: "meeting room 814", polygon: [[17.6, 7], [22.8, 7], [22.8, 11], [17.6, 11]]}
  - {number: "815", name: "library 815", polygon: [[22.8, 7], [28, 7], [28, 11], [22.8, 11]]}
# A door is cut out of the wall its centre lies on; its plate hangs beside it, facing plate_facing_deg.
doors:
  - {room: "801", center: [3, 5], width: 1.0, plate_facing_deg: 90}
  - {room: "802", center: [9, 5], width: 1.0, plate_facing_deg: 90}
  - {room: "803", center: [15, 5], width: 1.0, plate_facing_deg: 90}
  - {room: "804", center: [21, 5], width: 1.0, plate_facing_deg: 90}
  - {room: "805", center: [27, 5], width: 1.0, plate_facing_deg: 90}
  - {room: "806", center: [3, 13], width: 1.0, plate_facing_deg: -90}
  - {room: "807", center: [9, 13], width: 1.0, plate_facing_deg: -90}
  - {room: "808", center: [15, 13], width: 1.0, plate_facing_deg: -90}
  - {room: "809", center: [21, 13], width: 1.0, plate_facing_deg: -90}
  - {room: "810", center: [27, 13], width: 1.0, plate_facing_deg: -90}
  - {room: "811", center: [4.6, 7], width: 1.0, plate_facing_deg: -90}
  - {room: "812", center: [9.8, 11], width: 1.0, plate_facing_deg: 90}
  - {room: "813", center: [15, 7], width: 1.0, plate_facing_deg: -90}
  - {room: "814", center: [20.2, 11], width: 1.0, plate_facing_deg: 90}
  - {room: "815", center: [25.4, 7], width: 1.0, plate_facing_deg: -90}
objects:
  # room 801 (office 801)
  - {class: dining table, position: [1.3, 1.1, 0], yaw_deg: 0, size: [1.6, 0.8, 0.75]}
  - {class: laptop, position: [1.1, 1.1, 0.75], yaw_deg: 0, size: [0.35, 0.25, 0.25]}
  - {class: cup, position: [1.8, 1.3, 0.75], yaw_deg: 0, size: [0.09, 0.09, 0.11]}
  - {class: chair, position: [1.3, 2, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: tv, position: [4.6, 0.2, 0.9], yaw_deg: 0, size: [1, 0.1, 0.6]}
  - {class: potted plant, position: [5.4, 4.4, 0], yaw_deg: 0, size: [0.45, 0.45, 0.9]}
  # room 802 (lounge 802)
  - {class: couch, position: [10.6, 0.7, 0], yaw_deg: 0, size: [2, 0.9, 0.85]}
  - {class: tv, position: [6.25, 2, 0.6], yaw_deg: -90, size: [1.1, 0.1, 0.65]}
  - {class: potted plant, position: [6.6, 0.6, 0], yaw_deg: 0, size: [0.45, 0.45, 1]}
  - {class: book, position: [11.6, 3.5, 0], yaw_deg: 0, size: [0.25, 0.2, 0.06]}
  - {class: chair, position: [7.2, 3.8, 0], yaw_deg: 0, size: [0.6, 0.6, 0.9]}
  # room 803 (guest room 803)
  - {class: bed, position: [13.3, 1.05, 0], yaw_deg: -90, size: [1.9, 1.4, 0.6]}
  - {class: chair, position: [17, 3.8, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: book, position: [17.2, 0.6, 0], yaw_deg: 0, size: [0.3, 0.22, 0.08]}
  - {class: clock, position: [15, 0.05, 1.3], yaw_deg: 0, size: [0.3, 0.06, 0.3]}
  # room 804 (kitchen 804)
  - {class: refrigerator, position: [23.5, 0.5, 0], yaw_deg: 0, size: [0.7, 0.7, 1.8]}
  - {class: dining table, position: [19.4, 1.5, 0], yaw_deg: 0, size: [1.4, 0.9, 0.75]}
  - {class: cup, position: [19.1, 1.6, 0.75], yaw_deg: 0, size: [0.09, 0.09, 0.11]}
  - {class: bottle, position: [19.7, 1.3, 0.75], yaw_deg: 0, size: [0.08, 0.08, 0.28]}
  - {class: chair, position: [19.4, 2.4, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: microwave, position: [22.4, 0.3, 0.9], yaw_deg: 0, size: [0.5, 0.35, 0.3]}
  - {class: sink, position: [18.4, 4, 0], yaw_deg: -90, size: [0.6, 0.5, 0.9]}
  # room 805 (office 805)
  - {class: dining table, position: [25.3, 1.1, 0], yaw_deg: 0, size: [1.6, 0.8, 0.75]}
  - {class: laptop, position: [25.1, 1.1, 0.75], yaw_deg: 0, size: [0.35, 0.25, 0.25]}
  - {class: cup, position: [25.8, 1.3, 0.75], yaw_deg: 0, size: [0.09, 0.09, 0.11]}
  - {class: chair, position: [25.3, 2, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: tv, position: [28.6, 0.2, 0.9], yaw_deg: 0, size: [1, 0.1, 0.6]}
  - {class: potted plant, position: [29.4, 4.4, 0], yaw_deg: 0, size: [0.45, 0.45, 0.9]}
  # room 806 (office 806)
  - {class: dining table, position: [1.3, 16.9, 0], yaw_deg: 0, size: [1.6, 0.8, 0.75]}
  - {class: laptop, position: [1.1, 16.9, 0.75], yaw_deg: 0, size: [0.35, 0.25, 0.25]}
  - {class: cup, position: [1.8, 16.7, 0.75], yaw_deg: 0, size: [0.09, 0.09, 0.11]}
  - {class: chair, position: [1.3, 16, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: tv, position: [4.6, 17.8, 0.9], yaw_deg: 0, size: [1, 0.1, 0.6]}
  - {class: potted plant, position: [5.4, 13.6, 0], yaw_deg: 0, size: [0.45, 0.45, 0.9]}
  # room 807 (guest room 807)
  - {class: bed, position: [7.3, 16.95, 0], yaw_deg: 90, size: [1.9, 1.4, 0.6]}
  - {class: chair, position: [11, 14.2, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: book, position: [11.2, 17.4, 0], yaw_deg: 0, size: [0.3, 0.22, 0.08]}
  - {class: clock, position: [9, 17.95, 1.3], yaw_deg: 0, size: [0.3, 0.06, 0.3]}
  # room 808 (lounge 808)
  - {class: couch, position: [16.6, 17.3, 0], yaw_deg: 0, size: [2, 0.9, 0.85]}
  - {class: tv, position: [12.25, 16, 0.6], yaw_deg: 90, size: [1.1, 0.1, 0.65]}
  - {class: potted plant, position: [12.6, 17.4, 0], yaw_deg: 0, size: [0.45, 0.45, 1]}
  - {class: book, position: [17.6, 14.5, 0], yaw_deg: 0, size: [0.25, 0.2, 0.06]}
  - {class: chair, position: [13.2, 14.2, 0], yaw_deg: 0, size: [0.6, 0.6, 0.9]}
  # room 809 (kitchen 809)
  - {class: refrigerator, position: [23.5, 17.5, 0], yaw_deg: 0, size: [0.7, 0.7, 1.8]}
  - {class: dining table, position: [19.4, 16.5, 0], yaw_deg: 0, size: [1.4, 0.9, 0.75]}
  - {class: cup, position: [19.1, 16.4, 0.75], yaw_deg: 0, size: [0.09, 0.09, 0.11]}
  - {class: bottle, position: [19.7, 16.7, 0.75], yaw_deg: 0, size: [0.08, 0.08, 0.28]}
  - {class: chair, position: [19.4, 15.6, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: microwave, position: [22.4, 17.7, 0.9], yaw_deg: 0, size: [0.5, 0.35, 0.3]}
  - {class: sink, position: [18.4, 14, 0], yaw_deg: 90, size: [0.6, 0.5, 0.9]}
  # room 810 (office 810)
  - {class: dining table, position: [25.3, 16.9, 0], yaw_deg: 0, size: [1.6, 0.8, 0.75]}
  - {class: laptop, position: [25.1, 16.9, 0.75], yaw_deg: 0, size: [0.35, 0.25, 0.25]}
  - {class: cup, position: [25.8, 16.7, 0.75], yaw_deg: 0, size: [0.09, 0.09, 0.11]}
  - {class: chair, position: [25.3, 16, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: tv, position: [28.6, 17.8, 0.9], yaw_deg: 0, size: [1, 0.1, 0.6]}
  - {class: potted plant, position: [29.4, 13.6, 0], yaw_deg: 0, size: [0.45, 0.45, 0.9]}
  # room 811 (meeting room 811)
  - {class: dining table, position: [3.2, 9.8, 0], yaw_deg: 90, size: [1.8, 1, 0.75]}
  - {class: chair, position: [2.4, 9, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: chair, position: [2.4, 10.4, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: bottle, position: [3.2, 9.4, 0.75], yaw_deg: 0, size: [0.08, 0.08, 0.28]}
  - {class: tv, position: [6.6, 10.9, 0.8], yaw_deg: 0, size: [1.2, 0.1, 0.7]}
  - {class: potted plant, position: [6.8, 7.5, 0], yaw_deg: 0, size: [0.4, 0.4, 0.8]}
  # room 812 (storage 812)
  - {class: refrigerator, position: [7.7, 7.5, 0], yaw_deg: 0, size: [0.7, 0.7, 1.8]}
  - {class: bottle, position: [11.9, 7.3, 0], yaw_deg: 0, size: [0.1, 0.1, 0.3]}
  - {class: book, position: [11.7, 10, 0], yaw_deg: 0, size: [0.3, 0.22, 0.1]}
  # room 813 (washroom 813)
  - {class: toilet, position: [13, 10.5, 0], yaw_deg: 90, size: [0.7, 0.4, 0.75]}
  - {class: sink, position: [17, 10.7, 0], yaw_deg: 0, size: [0.6, 0.5, 0.9]}
  - {class: potted plant, position: [17.1, 7.6, 0], yaw_deg: 0, size: [0.35, 0.35, 0.7]}
  # room 814 (meeting room 814)
  - {class: dining table, position: [18.8, 8.2, 0], yaw_deg: -90, size: [1.8, 1, 0.75]}
  - {class: chair, position: [18, 9, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: chair, position: [18, 7.6, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: bottle, position: [18.8, 8.6, 0.75], yaw_deg: 0, size: [0.08, 0.08, 0.28]}
  - {class: tv, position: [22.2, 7.1, 0.8], yaw_deg: 0, size: [1.2, 0.1, 0.7]}
  - {class: potted plant, position: [22.4, 10.5, 0], yaw_deg: 0, size: [0.4, 0.4, 0.8]}
  # room 815 (library 815)
  - {class: couch, position: [24.1, 10.5, 0], yaw_deg: 0, size: [1.8, 0.9, 0.85]}
  - {class: book, position: [27.1, 10.6, 0], yaw_deg: 0, size: [0.3, 0.25, 0.12]}
  - {class: chair, position: [27.2, 9.5, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: vase, position: [23.3, 7.8, 0], yaw_deg: 0, size: [0.25, 0.25, 0.5]}
  - {class: laptop, position: [27.2, 8.2, 0], yaw_deg: 0, size: [0.35, 0.25, 0.25]}
  # corridor
  - {class: potted plant, position: [0.4, 12.6, 0], yaw_deg: 0, size: [0.45, 0.45, 1.0]}
  - {class: potted plant, position: [29.6, 5.4, 0], yaw_deg: 0, size: [0.45, 0.45, 1.0]}
  - {class: potted plant, position: [13.2, 12.65, 0], yaw_deg: 0, size: [0.45, 0.45, 1.0]}
  - {class: chair, position: [29.6, 9.0, 0], yaw_deg: 180, size: [0.5, 0.5, 0.9]}
robot:
  radius: 0.2
  wheel_diameter: 0.15      # D (seed 000 eq. 1)
  axle_length: 0.35         # W (eq. 3)
  encoder_resolution: 1024  # P, pulses per motor revolution
  gear_ratio: 30            # eta
  max_linear_speed: 0.6
  max_angular_speed: 1.2
  max_linear_accel: 0.8
  max_angular_accel: 3.0
sensors:
  laser: {mount: {xyz: [0.0, 0.0, 0.25], rpy_deg: [0, 0, 0]}, beams: 361, fov_deg: 180, max_range: 20.0, min_range: 0.05, rate: 5}
  rgbd: {mount: {xyz: [0.1, 0.0, 0.9], tilt_deg: 10}, width: 320, height: 240, fx: 262.5, fy: 262.5, cx: 159.5, cy: 119.5, rate: 3, min_depth: 0.3, max_depth: 6.0}
  # The monocular camera sits on the mast beside the RGB-D one (0.9 m; it was 0.5 m until 2026-12-14):
  # a ground-plane projection's depth error grows ~ d^2 / (f h), and seed 002's bottom-third rule
  # sees a 1.05-2.0 m floor band from here instead of 0.58-1.12 m. 320x240 at 4 Hz (640x480 at 2 Hz
  # until 2026-12-14; same field of view): at 2 Hz one seen object in six had only 1-2 detections,
  # mostly while the robot turned at a waypoint, and the four times cheaper frames keep the route's cost.
  mono: {mount: {xyz: [0.12, 0.0, 0.9], tilt_deg: 15}, width: 320, height: 240, fx: 250, fy: 250, cx: 159.5, cy: 119.5, rate: 4}
# The default route: along the corridor ring, into every room to its middle and out again, and once
# more along the south corridor to close the loop.
route:
  start_yaw_deg: 0
  waypoints:
    - [1, 6]
    - [3, 6]
    - [3, 2.5]
    - [2.2, 2.5]
    - [3.8, 2.5]
    - [3, 2.5]
    - [3, 6]
    - [4.6, 6]
    - [4.6, 9]
    - [4.1, 9]
    - [5.1, 9]
    - [4.6, 9]
    - [4.6, 6]
    - [9, 6]
    - [9, 2.5]
    - [8.2, 2.5]
    - [9.8, 2.5]
    - [9, 2.5]
    - [9, 6]
    - [15, 6]
    - [15, 2.5]
    - [14.2, 2.5]
    - [15.8, 2.5]
    - [15, 2.5]
    - [15, 6]
    - [15, 6]
    - [15, 9]
    - [14.5, 9]
    - [15.5, 9]
    - [15, 9]
    - [15, 6]
    - [21, 6]
    - [21, 2.5]
    - [20.2, 2.5]
    - [21.8, 2.5]
    - [21, 2.5]
    - [21, 6]
    - [25.4, 6]
    - [25.4, 9]
    - [24.9, 9]
    - [25.9, 9]
    - [25.4, 9]
    - [25.4, 6]
    - [27, 6]
    - [27, 2.5]
    - [26.2, 2.5]
    - [27.8, 2.5]
    - [27, 2.5]
    - [27, 6]
    - [29, 6]
    - [29, 12]
    - [27, 12]
    - [27, 15.5]
    - [26.2, 15.5]
    - [27.8, 15.5]
    - [27, 15.5]
    - [27, 12]
    - [21, 12]
    - [21, 15.5]
    - [20.2, 15.5]
    - [21.8, 15.5]
    - [21, 15.5]
    - [21, 12]
    - [20.2, 12]
    - [20.2, 9]
    - [19.7, 9]
    - [20.7, 9]
    - [20.2, 9]
    - [20.2, 12]
    - [15, 12]
    - [15, 15.5]
    - [14.2, 15.5]
    - [15.8, 15.5]
    - [15, 15.5]
    - [15, 12]
    - [9.8, 12]
    - [9.8, 9]
    - [9.3, 9]
    - [10.3, 9]
    - [9.8, 9]
    - [9.8, 12]
    - [9, 12]
    - [9, 15.5]
    - [8.2, 15.5]
    - [9.8, 15.5]
    - [9, 15.5]
    - [9, 12]
    - [3, 12]
    - [3, 15.5]
    - [2.2, 15.5]
    - [3.8, 15.5]
    - [3, 15.5]
    - [3, 12]
    - [1, 12]
    - [1, 6]
    - [8, 6]
