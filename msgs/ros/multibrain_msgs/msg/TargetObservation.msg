# What the robot's camera sees of the current target.
std_msgs/Header header
bool visible     # false: no target in view; angle and distance are then ignored
float64 angle    # rad, counter-clockwise (to the left) from the camera axis
float64 distance # m
bool all_reached  # the mission has no target left (every target reached)
