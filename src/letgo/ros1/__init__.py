"""letgo on a real Shadow hand under ROS 1 (``letgo ros1 node``, ``letgo ros1 play``).

* :mod:`letgo.ros1.messages`: ``sr_robot_msgs`` and letgo's own message and action types,
  generated from their text at run time (wire-compatible md5s).
* :mod:`letgo.ros1.bridge`: messages <-> the core's arrays (no ROS import: testable anywhere).
* :mod:`letgo.ros1.node`: the node.
* :mod:`letgo.ros1.player`: plays a letgo recording into the node over real topics.

Layer: above the core, like the replay and recording tools; the core never imports it. Only
``bridge`` imports without ROS; the rest needs Debian's ROS 1 Python packages.
"""
