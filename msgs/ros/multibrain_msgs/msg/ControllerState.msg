# The multi-brain controller's decision-tree state, once per control step.
std_msgs/Header header
string state            # the active brain's name, or "stop"
uint32 targets_reached  # targets reached so far
uint64 ignored_inputs   # observations dropped so far (non-finite or out of range)
float64[] commands      # rad: the hinge commands sent in this step
