# Sets the named analog output to value.
string name
uint16 value
