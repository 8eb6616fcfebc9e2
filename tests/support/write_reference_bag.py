#!/usr/bin/python3
"""Writes a ROS 1 bag with the reference writer (Debian's python3-rosbag and sensor_msgs), for
test_ros1_bag to read back: the aditof_roscpp topics of the paper's camera, lz4-compressed.
   write_reference_bag.py OUT.bag FRAMES WIDTH HEIGHT
depth[v][u] = 1000 + 7 v + u + 10 k (mm, mono16), IR[v][u] = (3 u + v + k) % 4096, one
CameraInfo (plumb_bob), stamps 1700000000 s + k / 30 s; the IR of frame k is written before its
depth, and frame 1 before frame 0 (bag time is the stamp), to check the reader's time order."""
import struct
import sys

import rosbag
import rospy
from sensor_msgs.msg import CameraInfo, Image

out, frames, w, h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])


def image(k, ir):
    m = Image()
    m.header.seq = k
    m.header.stamp = rospy.Time(1700000000, int(k * 1e9 / 30))
    m.header.frame_id = "aditof_ir_img" if ir else "aditof_depth_img"
    m.height, m.width, m.encoding, m.is_bigendian, m.step = h, w, "mono16", 0, 2 * w
    vals = [((3 * u + v + k) % 4096) if ir else (1000 + 7 * v + u + 10 * k) for v in range(h) for u in range(w)]
    m.data = struct.pack("<%dH" % len(vals), *vals)
    return m


info = CameraInfo()
info.header.stamp = rospy.Time(1700000000, 0)
info.header.frame_id = "aditof_camera_info"
info.height, info.width, info.distortion_model = h, w, "plumb_bob"
info.D = [-0.25, 0.08, 0.001, -0.0005, 0.0]
info.K = [70.5, 0, w / 2 - 0.5, 0, 71.0, h / 2 + 0.25, 0, 0, 1]
info.R = [1, 0, 0, 0, 1, 0, 0, 0, 1]
info.P = [70.5, 0, w / 2 - 0.5, 0, 0, 71.0, h / 2 + 0.25, 0, 0, 0, 1, 0]

with rosbag.Bag(out, "w", compression="lz4") as bag:
    bag.write("/aditof_roscpp/aditof_camera_info", info, info.header.stamp)
    order = [1, 0] + list(range(2, frames))
    for k in order[:frames]:
        ir, depth = image(k, True), image(k, False)
        bag.write("/aditof_roscpp/aditof_ir", ir, ir.header.stamp)
        bag.write("/aditof_roscpp/aditof_depth", depth, depth.header.stamp)
