# One navigator: buttons (0 = OK / wheel press, 1 = back, 2 = show), wheel position, lights.
string[] button_names
bool[] buttons
uint8 wheel
string[] light_names
bool[] lights
