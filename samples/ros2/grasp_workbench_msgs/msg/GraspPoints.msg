# The grasp followed in one image (gw::TrackedGrasp).
std_msgs/Header header
bool valid
bool new_grasp
ImagePoint p1
ImagePoint p2
string state   # "no grasp", "new grasp", "tracked", "from window", "unstable", "translated", "lost"
string status  # the state with its reason, for people
