// Depth only: the shadow map has no colour attachment.
void main()
{
}
