# Whether the arm has detected a collision.
Header header
bool collision_state
