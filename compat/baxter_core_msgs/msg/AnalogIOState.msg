# State of one analog input or output, with the time it was read.
time timestamp
float64 value
bool isInputOnly
