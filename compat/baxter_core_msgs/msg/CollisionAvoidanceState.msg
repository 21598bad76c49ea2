# Whether the arm is avoiding a collision (with the other arm, or with named objects).
Header header
bool other_arm
string[] collision_object
