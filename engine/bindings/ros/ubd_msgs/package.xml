<?xml version="1.0"?>
<package format="2">
  <name>ubd_msgs</name>
  <version>0.1.0</version>
  <description>Messages of the ubd ROS node: upper bodies with their orientation.</description>
  <maintainer email="ubd@localhost">ubd</maintainer>
  <license>BSD</license>
  <buildtool_depend>genmsg</buildtool_depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
