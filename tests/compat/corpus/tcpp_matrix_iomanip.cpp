// A 2D transformation matrix printed with iomanip.h's setw/setprecision.
#include <iostream.h>
#include <iomanip.h>
#include <graphics.h>
#include <conio.h>
#include <process.h>
#include <math.h>

void main()
{
    int gd = DETECT, gm;
    double m[3][3] = { {1, 0, 0}, {0, 1, 0}, {0, 0, 1} };
    double a = 30 * M_PI / 180;
    m[0][0] = cos(a); m[0][1] = -sin(a); m[0][2] = 100;
    m[1][0] = sin(a); m[1][1] = cos(a);  m[1][2] = 50;
    cout.setf(ios::fixed);
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            cout << setw(8) << setprecision(3) << m[i][j];
        cout << endl;
    }
    initgraph(&gd, &gm, "");
    if (graphresult() != grOk)
        exit(1);
    int px[4] = { 100, 250, 250, 100 }, py[4] = { 100, 100, 200, 200 };
    for (int k = 0; k < 4; k++) {
        int n = (k + 1) % 4;
        setcolor(WHITE);
        line(px[k], py[k], px[n], py[n]);
        setcolor(LIGHTRED);
        line(m[0][0] * px[k] + m[0][1] * py[k] + m[0][2], m[1][0] * px[k] + m[1][1] * py[k] + m[1][2],
             m[0][0] * px[n] + m[0][1] * py[n] + m[0][2], m[1][0] * px[n] + m[1][1] * py[n] + m[1][2]);
    }
    getch();
    closegraph();
}
