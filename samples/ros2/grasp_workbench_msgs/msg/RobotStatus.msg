# What the robot does and why (watchdog, refused command ...).
std_msgs/Header header
string state
string reason
uint32 commands_received
uint32 commands_refused
string controller  # who holds the robot's cmd_vel (one controller at a time), empty when free
