"""A real UR client, SDU's ur_rtde (PyPI `ur-rtde`), against `shared-control sim-robot`.

Run by .ci/run: starts the simulated controller, then checks that RTDEReceiveInterface reads
the simulator's joint positions (the home configuration of urdf/params.toml) with advancing
timestamps, and that RTDEControlInterface.speedJ moves the simulated arm as commanded.

    python tests/python/ur_rtde_check.py path/to/shared-control
"""

import subprocess
import sys
import time

import rtde_control
import rtde_receive

HOME = [3.3304, -1.6081, 1.4748, -1.5987, -1.5361, 0.0]


def main(binary):
    robot = subprocess.Popen([binary, "sim-robot"], stderr=subprocess.PIPE, text=True)
    try:
        # The server says where it listens once its ports are bound.
        line = robot.stderr.readline()
        assert "RTDE 127.0.0.1:30004" in line, line
        receive = rtde_receive.RTDEReceiveInterface("127.0.0.1")
        q0 = receive.getActualQ()
        assert all(abs(a - b) < 1e-6 for a, b in zip(q0, HOME)), q0
        t0 = receive.getTimestamp()
        time.sleep(0.3)
        t1 = receive.getTimestamp()
        assert 0.2 < t1 - t0 < 0.5, (t0, t1)

        control = rtde_control.RTDEControlInterface("127.0.0.1")
        for _ in range(10):
            control.speedJ([0.1, 0, 0, 0, 0, 0.2], 0.5, 0.1)
            time.sleep(0.05)
        control.speedStop(2.0)
        time.sleep(0.3)
        q1 = receive.getActualQ()
        dq = [b - a for a, b in zip(q0, q1)]
        assert 0.03 < dq[0] < 0.08, dq
        assert abs(dq[5] - 2 * dq[0]) < 0.1 * dq[5], dq
        assert all(abs(d) < 1e-6 for d in dq[1:5]), dq
        time.sleep(0.2)
        assert max(abs(v) for v in receive.getActualQd()) < 1e-3, "the arm came to rest"
        control.stopScript()
        control.disconnect()
        receive.disconnect()
        print(f"ur_rtde ok: read home, timestamps advance, speedJ moved q by {[round(d, 4) for d in dq]}")
    finally:
        robot.terminate()
        robot.wait(timeout=5)


if __name__ == "__main__":
    main(sys.argv[1])
