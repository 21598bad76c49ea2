# Sets the named digital output to value.
string name
bool value
