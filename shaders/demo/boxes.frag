in vec3 boxColour;
out vec4 colour;

void main() { colour = vec4(boxColour, 0.6); }
