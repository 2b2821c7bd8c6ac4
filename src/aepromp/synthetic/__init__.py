"""Procedural NTU RGB-D-like demonstrations, written in the real ``.skeleton`` format.

The real NTU RGB-D skeletons cannot be downloaded by the pipeline, so its first step writes
this stand-in, which every later stage treats exactly like real data (thesis section 4.1).

Kinematics (:mod:`.kinematics`, :mod:`.performers`) -- NTU bodies come from a Kinect v2
tracking real people. Here a body is the kinematic tree of :data:`aepromp.skeleton.BONES`
with per-performer bone lengths, driven by forward kinematics (FK): each frame is a root
position plus one swing-twist rotation per bone. Performers are young adults of 1.58-1.84 m
whose Kinect skeleton is smaller than their stature, as the Kinect's joints sit inside the
body (head to feet 1.2-1.4 m standing). The performer's frame has x to the performer's
left, y up and z forward.

Actions (:mod:`.scripts`, :mod:`.performances`) -- each of the five actions is a script of
joint-angle keyframes joined by minimum-jerk transitions (Flash & Hogan 1985) and holds,
after an idle lead-in, with a little torso and head sway throughout; tempo, amplitude,
durations, sitting and left-handed performances vary.

Recording (:mod:`.cameras`) -- as in NTU, three Kinects at about -45, 0 and +45 degrees
(camera ids 1, 2, 3) record the same performance at once: the motion depends on the sample
name without its camera, while each camera adds its own view, sensor noise and faults.
Output coordinates are Kinect camera space: metres, x to the sensor's left (seen from
behind it), y up, z away from the sensor.

Sensor (:mod:`.sensor`) -- a Kinect v2 model calibrated on the statistics of real NTU RGB-D
files (:mod:`aepromp.realism`): close to white frame-to-frame joint noise, worst at the
hands, hand tips, thumbs and feet, best at the torso, growing with the depth; slow per-joint
offsets that make the bone lengths vary by about 10 % within a file; a few hand "flips" per
file (the hand's joints jump by several cm for a few frames); inferred joints with a larger
error; the body line's hand states and lean.

Faults (:mod:`.faults`) -- files without skeleton, frames without body, furniture detected
as a second body, truncated files and occluded performers, as in the real release.

Randomness (:mod:`.streams`) -- every draw comes from a generator seeded by the data set
seed and the parts of the sample name (plus a tag per level: performer, setup, camera,
performance, faults), so a file is the same whatever else is generated and however many
workers run (:mod:`.dataset` writes the files).
"""

from __future__ import annotations

from .cameras import Camera, Recording, clean_joints, make_camera, record
from .dataset import (
    MANIFEST,
    MISSING_LIST,
    generate_dataset,
    generate_sample,
    sample_grid,
    setup_of,
    write_missing_list,
)
from .faults import FAULTS, truncate_file
from .kinematics import forward_kinematics, local_rotations, minimum_jerk, mirror_pose
from .performances import FPS, Performance, script_performance
from .performers import Performer, make_performer, performer_bone_lengths
from .scripts import ACTION_SCRIPTS, Key, joint_angles
from .sensor import round_significant

__all__ = [
    "ACTION_SCRIPTS",
    "FAULTS",
    "FPS",
    "MANIFEST",
    "MISSING_LIST",
    "Camera",
    "Key",
    "Performance",
    "Performer",
    "Recording",
    "clean_joints",
    "forward_kinematics",
    "generate_dataset",
    "generate_sample",
    "joint_angles",
    "local_rotations",
    "make_camera",
    "make_performer",
    "minimum_jerk",
    "mirror_pose",
    "performer_bone_lengths",
    "record",
    "round_significant",
    "sample_grid",
    "script_performance",
    "setup_of",
    "truncate_file",
    "write_missing_list",
]
