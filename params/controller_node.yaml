# controller_node parameters in the ROS 2 format (`--params-file params/controller_node.yaml`).
controller_node:
  ros__parameters:
    artifact: params/robots/quick.yaml
    control_rate: 60.0          # Hz
    use_sim_time: false         # true: step on /clock (rosgraph_msgs/msg/Clock)
    lockstep: false             # true: one step per new observation stamp (with sim_robot)
    observation_timeout: 0.5    # s: an older observation means "no target" (search)
    duration: 0.0               # s; 0 = until SIGINT
