// <winbgim.h> and the standard <iostream> with "using namespace std".
#include <winbgim.h>
#include <iostream>
using namespace std;

int x0 = 100, x1 = 540;

int main()
{
    initwindow(640, 480, "winbgim.h");
    setcolor(LIGHTCYAN);
    rectangle(x0, 100, x1, 380);
    setcurrentwindow(getcurrentwindow());
    cout << "current window " << getcurrentwindow() << ", result " << graphresult() << endl;
    setcurrentwindow(3);
    cout << "window 3: " << grapherrormsg(graphresult()) << endl;
    getch();
    closegraph();
    return 0;
}
