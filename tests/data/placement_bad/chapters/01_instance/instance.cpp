// The instance, where it belongs.
void f() {
    vkCreateInstance(0, 0, 0);
}
