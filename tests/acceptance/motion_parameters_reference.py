#!/usr/bin/env python3
"""tests/acceptance/motion_parameters_reference.py -- prints the pytransform3d and DQ Robotics
values pasted into tests/test_motion_parameters.cpp. Not run by the tests:
    python3 -m venv venv && venv/bin/pip install pytransform3d dqrobotics numpy
    venv/bin/python tests/acceptance/motion_parameters_reference.py
(pytransform3d 3.18.0, dqrobotics 26.4.0a7, numpy 2.4.6 produced the pasted values.)"""
import numpy as np
np.set_printoptions(precision=17)
import pytransform3d.transformations as pt
import pytransform3d.rotations as pr
from dqrobotics import DQ, E_, Ad, Adsharp, conj, sharp, log as dqlog
print("pytransform3d", __import__("pytransform3d").__version__)
q = np.array([1.0, -1.0, 0.5]); s = np.array([1.0, 2.0, 2.0]) / 3.0; h = 0.3; theta = 2.0
dq = pt.dual_quaternion_from_screw_parameters(q, s, h, theta)
print("dq", repr(dq))
A = pt.transform_from_dual_quaternion(dq)
Stheta = pt.exponential_coordinates_from_transform(A)
print("Stheta", repr(Stheta))
S, th = pt.screw_axis_from_exponential_coordinates(Stheta)
print("S", repr(S), "theta", repr(th))
qq, ss, hh = pt.screw_parameters_from_screw_axis(S)
print("screw params", repr(qq), repr(ss), repr(hh))
print("dq_from_Stheta", repr(pt.dual_quaternion_from_transform(pt.transform_from_exponential_coordinates(np.array([0.4,-1.1,2.3,0.7,-0.2,1.5])))))
print("dq_conj", repr(pt.dq_conj(dq)), "dq_q_conj", repr(pt.dq_q_conj(dq)))
# pure translation
At = pt.transform_from(np.eye(3), np.array([1.0,2.0,-2.0]))
print("Stheta_translation", repr(pt.exponential_coordinates_from_transform(At)))
St, tht = pt.screw_axis_from_exponential_coordinates(pt.exponential_coordinates_from_transform(At))
print("S_t", repr(St), repr(tht), pt.screw_parameters_from_screw_axis(St))
# a rotation by 3.5 rad (beyond pi)
dq2 = pt.dual_quaternion_from_screw_parameters(np.array([0.0,1.0,0.0]), np.array([0.0,0.0,1.0]), 0.5, 3.5)
print("dq2", repr(dq2))
print("Stheta2", repr(pt.exponential_coordinates_from_transform(pt.transform_from_dual_quaternion(dq2))))
# DQ Robotics
x = DQ(list(dq))
print("dqr rotation_angle", repr(x.rotation_angle()), "axis", x.rotation_axis().vec3(), "translation", x.translation().vec3())
print("dqr log", x.log().vec8())
l = DQ([0, 0.0, 0.6, 0.8, 0, 1.0, -0.8, 0.6])  # line dir (0,.6,.8), moment (1,-.8,.6): dir.m = 0
print("dqr Ad line", Ad(x, l).vec8())
pl = DQ([0, 0.0, 0.0, 1.0, 2.0, 0, 0, 0])  # plane n=(0,0,1), d = 2 (z = 2)
print("dqr Adsharp plane", Adsharp(x, pl).vec8())
print("dqr sharp", sharp(x).vec8(), "conj", conj(x).vec8())
x2 = DQ(list(dq2))
print("dqr2 rotation_angle", repr(x2.rotation_angle()), x2.rotation_axis().vec3())
# the screw by 1.2 rad and 0.6 along z through O: DQ Robotics' log equals the screw log there
from dqrobotics import log as dq_log
c, s_ = np.cos(0.6), np.sin(0.6); rz = DQ([c, 0, 0, s_]); xz = rz + E_ * 0.5 * DQ([0, 0, 0, 0.6]) * rz
print("dqr log screw through O", dq_log(xz).vec8())
# axis-angle of a quaternion with a negative scalar part
qn = np.array([-0.4, 0.5, -0.3, np.sqrt(1 - 0.16 - 0.25 - 0.09)])
print("axis_angle_from_quaternion", repr(pr.axis_angle_from_quaternion(qn)))
