#pragma once

// aras-gateway --decode --dbc FILE --can URL [...]: decoded frames as JSON lines, no DDS.
int decode_main(int argc, char** argv);
