// int main(int argc, char **argv) in C++ keeps its own exit status.
#include <iostream.h>
#include <graphics.h>
#include <conio.h>

int main(int argc, char **argv)
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    rectangle(10, 10, 100 + argc * 10, 100);
    cout << "argc " << argc << (argv[0] != 0 ? " with a name" : "") << endl;
    getch();
    closegraph();
    return 3;
}
