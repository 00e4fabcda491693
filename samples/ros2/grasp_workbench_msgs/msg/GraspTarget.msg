# The target grasp points (gw::TargetResult), in the order left p1, left p2, right p1, right p2;
# target_m in each camera's frame (metres).
std_msgs/Header header
string status
string message
ImagePoint[4] target_px
geometry_msgs/Point[4] target_m
