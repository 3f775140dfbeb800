"""MICO kinematics and the collision check from Python."""

import numpy as np
import pytest
import telos
from conftest import SCENARIO

# The scenario's `robot.start: home`, the Kinova home configuration (rad).
HOME = list(telos.load_scenario(str(SCENARIO)).start)


def test_fk_is_the_last_link_frame_and_a_rigid_transform():
    for q in (np.zeros(6), np.array(HOME), np.array([0.3, 2.5, 1.2, -0.4, 0.9, 2.0])):
        T = telos.forward_kinematics(q)
        frames = telos.link_frames(q)
        assert frames.shape == (7, 4, 4)
        assert np.array_equal(frames[0], np.eye(4))
        assert np.array_equal(frames[6], T)
        R = T[:3, :3]
        assert np.allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-12)
        assert np.array_equal(T[3], [0, 0, 0, 1])


def test_joint_one_turns_the_hand_about_the_base_z_axis():
    q = np.array(HOME)
    p0 = telos.forward_kinematics(q)[:3, 3]
    q[0] += np.pi / 2
    p1 = telos.forward_kinematics(q)[:3, 3]
    # Rotating joint 1 by ±90° (the sign is the actuator's direction) turns (x, y) by a right
    # angle and keeps the height.
    assert p1[2] == pytest.approx(p0[2], abs=1e-12)
    assert np.hypot(p1[0], p1[1]) == pytest.approx(np.hypot(p0[0], p0[1]), abs=1e-12)
    assert abs(p0[0] * p1[0] + p0[1] * p1[1]) < 1e-12


def test_the_jacobians_linear_rows_are_the_derivative_of_fk():
    q = np.array([0.3, 2.5, 1.2, -0.4, 0.9, 2.0])
    J = telos.jacobian(q)
    assert J.shape == (6, 6)
    h = 1e-6
    for j in range(6):
        dq = np.zeros(6)
        dq[j] = h
        dp = (telos.forward_kinematics(q + dq)[:3, 3] - telos.forward_kinematics(q - dq)[:3, 3])
        assert np.allclose(dp / (2 * h), J[:3, j], atol=1e-7)


def test_the_start_is_free_and_a_hand_in_the_table_collides():
    scenario = telos.load_scenario(str(SCENARIO))
    world = scenario.collision_world()
    free = world.collide(scenario.start)
    assert free == {"in_collision": False, "a": None, "b": None}
    assert world.distance(scenario.start)["distance"] > 0
    # q2 = 0 (home has q2 near π, the upper arm up) swings the upper arm down into the table.
    down = np.array(HOME)
    down[1] = 0.0
    hit = world.collide(down, self_collision=False)
    assert hit["in_collision"]
    assert "table" in (hit["a"], hit["b"])
    assert world.distance(down, self_collision=False)["distance"] < 0


def test_non_finite_joints_are_refused():
    with pytest.raises(ValueError, match="six finite joint angles"):
        telos.forward_kinematics([0, 0, np.nan, 0, 0, 0])
