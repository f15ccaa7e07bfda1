#!/usr/bin/python3
"""Listens to rfgo_node while a bag plays at 1x and prints the live-rate figures: IMU messages sent and
accepted, IMU samples dropped (diagnostics), odometry/imu rate against the IMU rate, and the
epoch-to-odometry latency (FusionStatus.latency_s) median / p99. Used by bench/node_live_rate.sh."""
import sys
import time

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from rfgo.msg import FusionStatus
from sensor_msgs.msg import Imu

counts = {"imu": 0, "odometry_imu": 0, "odometry": 0, "status": 0, "running": 0}
first_last = {}
latencies = []
solves = []  # solve + covariance of the processed epochs [s]
diagnostics = {}


def stamp(name, message):
    t = message.header.stamp.to_sec()
    first_last.setdefault(name, [t, t])[1] = t


def on_imu(message):
    counts["imu"] += 1
    stamp("imu", message)


def on_odometry_imu(message):
    counts["odometry_imu"] += 1
    stamp("odometry_imu", message)


def on_odometry(message):
    counts["odometry"] += 1


def on_status(message):
    counts["status"] += 1
    counts["running"] += message.state == FusionStatus.STATE_RUNNING
    if message.latency_s == message.latency_s:  # not NaN
        latencies.append(message.latency_s)
        solves.append(message.solve_time_s + message.covariance_time_s)


def on_diagnostics(message):
    for status in message.status:
        for pair in status.values:
            diagnostics[pair.key] = pair.value


def quantile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))] if ordered else float("nan")


def main():
    duration_s = float(sys.argv[1])
    rospy.init_node("rfgo_live_rate", anonymous=True)
    rospy.Subscriber("/imu", Imu, on_imu, queue_size=10000, tcp_nodelay=True)
    rospy.Subscriber("/odometry/imu", Odometry, on_odometry_imu, queue_size=10000, tcp_nodelay=True)
    rospy.Subscriber("/odometry", Odometry, on_odometry, queue_size=1000)
    rospy.Subscriber("/fusion_status", FusionStatus, on_status, queue_size=1000)
    rospy.Subscriber("/diagnostics", DiagnosticArray, on_diagnostics, queue_size=100)
    end = time.time() + duration_s
    while time.time() < end and not rospy.is_shutdown():
        time.sleep(0.2)
    imu_span = first_last.get("imu", [0, 0])
    out_span = first_last.get("odometry_imu", [0, 0])
    print("IMU messages seen by the listener: %d over %.1f s of data (%.1f Hz)" %
          (counts["imu"], imu_span[1] - imu_span[0], counts["imu"] / max(imu_span[1] - imu_span[0], 1e-9)))
    print("odometry/imu messages: %d over %.1f s of data (%.1f Hz)" %
          (counts["odometry_imu"], out_span[1] - out_span[0],
           counts["odometry_imu"] / max(out_span[1] - out_span[0], 1e-9)))
    print("odometry (epoch rate): %d, fusion_status: %d (RUNNING %d)" % (counts["odometry"], counts["status"], counts["running"]))
    print("epoch-to-odometry latency over %d epochs: median %.1f ms, p99 %.1f ms, max %.1f ms" %
          (len(latencies), 1e3 * quantile(latencies, 0.5), 1e3 * quantile(latencies, 0.99),
           1e3 * max(latencies) if latencies else float("nan")))
    print("solve + covariance over the same epochs: median %.1f ms, p99 %.1f ms; latency p99 / solve p99 = %.2f" %
          (1e3 * quantile(solves, 0.5), 1e3 * quantile(solves, 0.99),
           quantile(latencies, 0.99) / max(quantile(solves, 0.99), 1e-9)))
    waits = [latency - solve for latency, solve in zip(latencies, solves)]
    print("latency less the solve (waiting for the IMU to pass the epoch, queueing): median %.1f ms, p99 %.1f ms" %
          (1e3 * quantile(waits, 0.5), 1e3 * quantile(waits, 0.99)))
    for key in ["/imu accepted", "/imu issues", "IMU dropped: queue full", "IMU dropped: out of order",
                "IMU dropped: duplicate stamp", "IMU dropped: isolated time jump", "IMU rejected by the estimator",
                "IMU queue high water", "IMU rate [Hz]", "odometry/imu outputs", "odometry/imu thinned (CPU budget)",
                "odometry/imu latency median", "odometry/imu latency p99", "epoch-to-odometry latency median",
                "epoch-to-odometry latency p99", "epochs dropped: queue full"]:
        print("diagnostics %s: %s" % (key, diagnostics.get(key, "?")))


if __name__ == "__main__":
    main()
