# Several endpoint states, by name.
string[] names
EndpointState[] states
