/*
 * animation.c - Syllabus extra S10 (syllabus item 10): animation with double buffering.
 *
 * A moving car, a bouncing ball or a ticking clock. Each frame is drawn on
 * the page that is not being shown (setactivepage), then shown whole
 * (setvisualpage), then the program waits (delay): the viewer never sees a
 * half-drawn frame, which is what double buffering is for.
 */
#include <barebgi.h>
#include <conio.h>
#include <graphics.h>
#include <math.h>
#include <string.h>

#include "lab.h"
#include "views.h"
#include "motion.h"

#define PI 3.14159265358979323846

static const struct lab_param params[] = {
    { "scene", LAB_CHOICE, 0, 0, "car", "car|ball|clock", "what moves", 0, 0 },
    { "frame", LAB_INT, 0, 100000, "0", NULL, "the frame the still picture shows", 0, 0 },
    { "frames", LAB_INT, 1, 100000, "150",
      NULL, "frames to play (the memory backend stops there; a screen plays until Esc)", 0, 0 },
    { "delay", LAB_INT, 0, 2000, "40", NULL, "milliseconds between frames", 0, 0 },
};

/* The scenes are laid out for 640x480; z stretches them over the canvas
 * (lab_scene_zoom640, 1 at 640x480), S() maps a length or coordinate. */
static double z = 1;
#define S(v) lab_iround((v) * z)

static void car(const struct lab_anim_frame *f)
{
    int x = S(f->x), y = S(f->y), r = S(LAB_CAR_WHEEL_R);
    int body[] = { x, y - S(20), x + S(140), y - S(20), x + S(140), y - S(45), x + S(105), y - S(48),
                   x + S(85), y - S(75), x + S(35), y - S(75), x + S(15), y - S(48), x, y - S(45) };
    int glass[] = { x + S(40), y - S(70), x + S(80), y - S(70), x + S(97), y - S(49), x + S(24), y - S(49) };

    setcolor(WHITE);
    setfillstyle(SOLID_FILL, LIGHTRED);
    fillpoly(8, body);
    setfillstyle(SOLID_FILL, LIGHTCYAN);
    fillpoly(4, glass);
    /* wheels roll: the spokes turn by distance / radius (clockwise on screen) */
    for (int w = 0; w < 2; w++) {
        int cx = x + S(w ? 110 : 30), cy = y - S(20 - 6);
        setfillstyle(SOLID_FILL, DARKGRAY);
        setcolor(LIGHTGRAY);
        fillellipse(cx, cy, r, r);
        for (int s = 0; s < 3; s++) {
            double a = f->wheel + s * PI / 3;
            line(cx - lab_iround(r * cos(a)), cy - lab_iround(r * sin(a)),
                 cx + lab_iround(r * cos(a)), cy + lab_iround(r * sin(a)));
        }
    }
}

static void ball(const struct lab_anim_frame *f)
{
    int x = S(f->x), y = S(f->y), r = S(LAB_BALL_R);
    /* the shadow shrinks as the ball rises */
    double up = (LAB_BALL_FLOOR - f->y) / (LAB_BALL_FLOOR - LAB_BALL_TOP);
    int sr = lab_iround(r * (1.0 - 0.6 * up));

    setcolor(DARKGRAY);
    setfillstyle(SOLID_FILL, DARKGRAY);
    fillellipse(x, S(LAB_BALL_FLOOR) + r + S(4), sr > 1 ? sr : 1, S(3));
    setcolor(YELLOW);
    setfillstyle(SOLID_FILL, f->bounce ? WHITE : YELLOW);
    fillellipse(x, y, r, r);
}

static void hand(int cx, int cy, double deg, int len, int color)
{
    double a = deg * PI / 180; /* clockwise from 12: x = sin, y = -cos on screen */
    setcolor(color);
    line(cx, cy, cx + lab_iround(len * sin(a)), cy - lab_iround(len * cos(a)));
}

static void clock_face(const struct lab_anim_frame *f)
{
    int cx = S(320), cy = S(250), r = S(160);

    setcolor(WHITE);
    circle(cx, cy, r);
    for (int i = 0; i < 60; i++) {
        double a = i * PI / 30;
        int in = i % 5 ? r - S(8) : r - S(20);
        line(cx + lab_iround(in * sin(a)), cy - lab_iround(in * cos(a)),
             cx + lab_iround(r * sin(a)), cy - lab_iround(r * cos(a)));
    }
    setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
    hand(cx, cy, f->hour, S(90), LIGHTCYAN);
    hand(cx, cy, f->min, S(130), LIGHTGREEN);
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    hand(cx, cy, f->sec, S(145), LIGHTRED);
    setfillstyle(SOLID_FILL, WHITE);
    fillellipse(cx, cy, S(4), S(4));
}

void lab_anim_draw_frame(enum lab_anim_scene scene, int k)
{
    struct lab_anim_frame f;

    lab_anim_frame(scene, k, &f);
    z = lab_scene_zoom640();
    if (scene == LAB_ANIM_CAR) {
        setcolor(DARKGRAY);
        line(0, S((int)f.y + 1), getmaxx(), S((int)f.y + 1));
        car(&f);
    } else if (scene == LAB_ANIM_BALL) {
        int floor_y = S((int)(LAB_BALL_FLOOR + LAB_BALL_R + 1));
        setcolor(DARKGRAY);
        line(0, floor_y, getmaxx(), floor_y);
        rectangle(S((int)LAB_BALL_LEFT - 1), S(40), S((int)LAB_BALL_RIGHT + 1), floor_y);
        ball(&f);
    } else {
        clock_face(&f);
    }
    struct lab_frame fr;
    lab_frame_current(&fr);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, fr.scale);
    lab_label(8 * fr.scale, getmaxy() - 12 * fr.scale, LIGHTGRAY, "frame %d", k);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
}

int lab_anim_run(enum lab_anim_scene scene, int first, int n, int ms,
                 void (*after_flip)(int k, void *user), void *user)
{
    int shown = 0, page = getvisualpage();

    for (int k = first; n <= 0 || shown < n; k++) {
        page = page == 0 ? 1 : 0; /* draw where the viewer is not looking */
        setactivepage(page);
        cleardevice();
        lab_anim_draw_frame(scene, k);
        setvisualpage(page);
        shown++;
        if (after_flip)
            after_flip(k, user);
        delay((unsigned)ms);
        if (kbhit()) {
            int c = getch();
            if (c == 0)
                getch(); /* an extended key: its scan code follows */
            else if (c == 27)
                break;
        }
    }
    setactivepage(getvisualpage()); /* further drawing goes where it is seen */
    return shown;
}

static int compute(const struct lab_args *a, struct lab_result *r)
{
    int scene = lab_choice(a, "scene"), frames = lab_int(a, "frames");
    struct lab_anim_frame f;

    lab_trace_note(&r->trace, "scene %s, %d frames, %d ms apart", lab_choice_word(a, "scene"),
                   frames, lab_int(a, "delay"));
    if (scene == LAB_ANIM_CAR)
        lab_trace_header(&r->trace, "frame|x|wheel turn (rad)");
    else if (scene == LAB_ANIM_BALL)
        lab_trace_header(&r->trace, "frame|x|y|bounce");
    else
        lab_trace_header(&r->trace, "frame|second hand|minute hand|hour hand");
    /* the first frames, as a table; more would say nothing new */
    for (int k = 0; k < frames && k < 60; k++) {
        lab_anim_frame(scene, k, &f);
        if (scene == LAB_ANIM_CAR)
            lab_trace_row(&r->trace, "%d|%.1f|%.3f", k, f.x, f.wheel);
        else if (scene == LAB_ANIM_BALL)
            lab_trace_row(&r->trace, "%d|%.1f|%.1f|%s", k, f.x, f.y, f.bounce ? "yes" : "");
        else
            lab_trace_row(&r->trace, "%d|%.1f|%.1f|%.2f", k, f.sec, f.min, f.hour);
    }
    return 0;
}

static void draw(const struct lab_args *a, const struct lab_result *r)
{
    (void)r;
    lab_caption(a->module);
    lab_anim_draw_frame(lab_choice(a, "scene"), lab_int(a, "frame"));
}

static void play(const struct lab_args *a, const struct lab_result *r)
{
    const char *backend = bgi_backend_name();
    int unattended = backend && strcmp(backend, "memory") == 0;

    (void)r;
    lab_anim_run(lab_choice(a, "scene"), lab_int(a, "frame"), unattended ? lab_int(a, "frames") : 0,
                 lab_int(a, "delay"), NULL, NULL);
}

static const struct lab_qa pre[] = {
    { "What is animation?",
      "Showing a sequence of still pictures (frames), each a little different, fast enough "
      "(about 12 or more a second) that the eye sees motion." },
    { "Why draw on a page that is not shown?",
      "Clearing and redrawing the visible screen lets the viewer see half-drawn frames: "
      "flicker. Drawing off screen and then showing the finished page hides the work." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "How fast do the car's wheels turn?",
      "Rolling without slipping: the turn angle is distance / radius radians, 4/14 rad a "
      "frame here." },
    { "How is the ball's bounce computed?",
      "Free fall y = top + g t^2 / 2 from the top takes T = sqrt(2 h / g) frames to reach "
      "the floor; an elastic bounce runs the fall backwards, so y repeats every 2T." },
    { "What do setactivepage and setvisualpage do?",
      "setactivepage chooses the page drawing goes to, setvisualpage the page the screen "
      "shows; alternating them between pages 0 and 1 is double buffering." },
    { NULL, NULL }
};

const struct lab_module lab_module_animation = {
    .name = "animation",
    .number = "S10",
    .title = "Animation: moving car, bouncing ball, clock",
    .aim = "Animate a moving car, a bouncing ball or a clock without flicker, drawing each "
           "frame off screen (double buffering) and pacing them with delay().",
    .method = "frame k: positions in closed form (car x = 4k, ball by free fall, clock hands\n"
              "by the time). Loop: setactivepage(hidden); cleardevice(); draw frame k;\n"
              "setvisualpage(hidden); delay(ms); Esc stops.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = draw,
    .play = play,
};
