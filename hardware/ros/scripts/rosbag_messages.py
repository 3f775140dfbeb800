#!/usr/bin/python3
"""Prints the messages of a rosbag that `telos import rosbag` reads, one per line, for telos to
convert (telos computes the kinematics and the interface model itself). Reads the bag with
Debian's python3-rosbag.

usage: rosbag_messages.py BAG

Output, in record-time order per topic (times in ns since the epoch, lists separated by ';'):
  topic,<topic>,<type>                                  every topic of the bag
  joint_state,<topic>,<t_ns>,<names>,<positions>        sensor_msgs/JointState
  joy,<topic>,<t_ns>,<axes>,<buttons>                   sensor_msgs/Joy
  string,<topic>,<t_ns>,<data>                          std_msgs/String
  error,<what>                                          the bag cannot be read (exit status 2)
Floats are printed with repr (shortest text that reads back to the same double).
"""
import sys


def fail(what):
    print("error," + " ".join(str(what).split()))
    sys.exit(2)


def main(argv):
    if len(argv) != 1:
        fail("usage: rosbag_messages.py BAG")
    try:
        import rosbag
    except ImportError as e:
        fail(f"cannot import rosbag (install python3-rosbag): {e}")
    try:
        bag = rosbag.Bag(argv[0], "r")
    except Exception as e:  # rosbag raises several kinds (ROSBagException, OSError, ...)
        fail(f"cannot read the bag: {e}")
    with bag:
        topics = bag.get_type_and_topic_info().topics
        for topic in sorted(topics):
            print(f"topic,{topic},{topics[topic].msg_type}")
        kinds = {"sensor_msgs/JointState": "joint_state", "sensor_msgs/Joy": "joy",
                 "std_msgs/String": "string"}
        wanted = [t for t in sorted(topics) if topics[t].msg_type in kinds]
        if not wanted:
            return
        try:
            for topic, msg, t in bag.read_messages(topics=wanted):
                kind = kinds[topics[topic].msg_type]
                head = f"{kind},{topic},{t.to_nsec()}"
                if kind == "joint_state":
                    print(f"{head},{';'.join(msg.name)},{';'.join(repr(float(p)) for p in msg.position)}")
                elif kind == "joy":
                    print(f"{head},{';'.join(repr(float(a)) for a in msg.axes)},"
                          f"{';'.join(str(int(b)) for b in msg.buttons)}")
                else:
                    print(f"{head},{' '.join(msg.data.split())}")
        except Exception as e:
            fail(f"cannot read a message: {e}")


if __name__ == "__main__":
    main(sys.argv[1:])
