// Points written to a file with ofstream and read back with ifstream (fstream.h).
#include <fstream.h>
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm, x, y, n = 0, px[20], py[20];
    ofstream out("points.txt");
    for (int i = 0; i < 6; i++)
        out << 320 + (i % 2 ? 80 : 180) * (i < 3 ? 1 : -1) << " " << 140 + i * 40 << endl;
    out.close();
    ifstream in("points.txt");
    while (n < 20 && in >> x >> y) {
        px[n] = x;
        py[n] = y;
        n++;
    }
    cout << n << " points" << endl;
    initgraph(&gd, &gm, "");
    for (int k = 0; k < n; k++)
        line(px[k], py[k], px[(k + 1) % n], py[(k + 1) % n]);
    getch();
    closegraph();
}
