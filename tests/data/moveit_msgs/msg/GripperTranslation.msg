# The field list of moveit_msgs/GripperTranslation (MoveIt 1), for the export's test.
geometry_msgs/Vector3Stamped direction
float32 desired_distance
float32 min_distance
