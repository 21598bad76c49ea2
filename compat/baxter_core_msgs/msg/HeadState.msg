# Head pan angle (rad) and motion flags.
float32 pan
bool isTurning
bool isNodding
bool isPanEnabled
