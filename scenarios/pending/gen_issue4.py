import math, os
ROOT='/work/main'
def fmt(v):
    s=('%.3f'%v).rstrip('0').rstrip('.')
    return '0' if s in ('-0','') else s
def vec(v): return '['+', '.join(fmt(x) for x in v)+']'

class Trace:
    def __init__(s, dur, half=75, y=200, seed=1, noise=0.0):
        s.dur=dur; s.half=half; s.y=y; s.seed=seed; s.noise=noise
        s.kf={'left':[], 'right':[]}; s.ev=[]
        s.off=[0,0,0]; s.rpy={'left':[0,0,0],'right':[0,0,0]}; s.halfd=half
    def pose(s, side):
        sx=-1 if side=='left' else 1
        return [sx*s.halfd+s.off[0], s.y+s.off[1], s.off[2]]
    def key(s, t, off=None, rpy=None, rpy_side=None, half=None, ease=None):
        if off is not None: s.off=list(off)
        if half is not None: s.halfd=half
        for side in ('left','right'):
            if rpy is not None and (rpy_side is None or rpy_side==side): s.rpy[side]=list(rpy)
            k='{t: %s, palm_mm: %s, rpy_deg: %s%s}'%(fmt(t), vec(s.pose(side)), vec(s.rpy[side]), ', ease: '+ease if ease else '')
            s.kf[side].append(k)
    def hold(s,t): s.key(t)
    def event(s, text): s.ev.append(text)
    def write(s, name, comment):
        out=['# '+l for l in comment.strip().split('\n')]
        out+=['version: 1','duration_s: %s'%fmt(s.dur),'seed: %d'%s.seed]
        if s.noise>0: out.append('noise: {position_mm: %s}'%fmt(s.noise))
        out.append('hands:')
        for side in ('left','right'):
            sx=-1 if side=='left' else 1
            out.append('  %s:'%side)
            out.append('    start: {palm_mm: %s}'%vec([sx*s.half,s.y,0]))
            if s.kf[side]:
                out.append('    keyframes:')
                out+=['      - '+k for k in s.kf[side]]
        if s.ev:
            out.append('events:'); out+=['  - '+e for e in s.ev]
        open(os.path.join(ROOT,'traces',name+'.yaml'),'w').write('\n'.join(out)+'\n')

def scenario_path(name):
    # a scenario that passed lives in scenarios/; one not yet passing in scenarios/pending/
    top=os.path.join(ROOT,'scenarios',name+'.yaml')
    return top if os.path.exists(top) else os.path.join(ROOT,'scenarios','pending',name+'.yaml')

def scenario(name, desc, trace, mode, expect, render, options=None, extra=None):
    out=['# '+l for l in desc.strip().split('\n')]
    out+=['version: 1','description: "'+desc.strip().split('\n')[0].replace('"',"'")+'"','trace: traces/%s.yaml'%trace,
          'start_pose_deg: [0, 0, 0, 0, 90, 0]','mode: '+mode]
    if extra: out+=extra
    if options: out.append('options: {'+', '.join('%s: %s'%kv for kv in options.items())+'}')
    out.append('expect:')
    out+=['  - '+e for e in expect]
    out.append('render:')
    out.append('  times_s: '+vec(render))
    open(scenario_path(name),'w').write('\n'.join(out)+'\n')

# ---------- linear axes ----------
def linear_axes(name, segs, desc, tcomment):
    T0=1.0; L=1.6
    tr=Trace(T0+L*len(segs)+0.6, seed=21, noise=0.3)
    tr.event('{t: 0.5, clap: {}}')
    exp=[]
    for k,(off,rpy,lin,ang) in enumerate(segs):
        T=T0+L*k
        # the first segment starts from rest; later ones start where the last one ended
        # (T equals the previous segment's T+1.6 keyframe, which is already at the origin)
        if k==0: tr.key(T, off=[0,0,0], rpy=[0,0,0])
        tr.key(T+0.3, off=off, rpy=rpy)
        tr.key(T+1.3)
        tr.key(T+1.6, off=[0,0,0], rpy=[0,0,0])
        exp.append('tcp_twist: {from_s: %s, to_s: %s, linear_mm_s: %s, angular_deg_s: %s, tolerance_pct: 2}'%(fmt(T+0.5),fmt(T+1.3),vec(lin),vec(ang)))
    tr.event('{t: %s, clap: {}}'%fmt(tr.dur-0.3))
    tr.write(name, tcomment)
    exp+=['joint_range: {}','no_contact: {}']
    scenario(name, desc, name, 'linear', exp, [T0+0.9])

W=5.7296  # 0.1 rad/s in deg/s
linear_axes('linear_translation',
 [([0,0,150],[0,0,0],[40,0,0],[0,0,0]), ([0,0,-150],[0,0,0],[-40,0,0],[0,0,0]),
  ([150,0,0],[0,0,0],[0,40,0],[0,0,0]), ([-150,0,0],[0,0,0],[0,-40,0],[0,0,0]),
  ([0,150,0],[0,0,0],[0,0,40],[0,0,0]), ([0,-150,0],[0,0,0],[0,0,-40],[0,0,0])],
 '''linear commandment along each robot axis both ways: speed = 40 mm/s x medium 1 x modulation 1 within 2%
Hands 150 mm apart (modulation 1); each segment pushes the sphere 150 mm past the
origin (beyond the 100 mm dead band) along one sensor axis for 1 s: sensor +z -> robot
+X, sensor +x -> robot +Y, sensor +y -> robot +Z. The mean TCP site velocity from
MuJoCo over each hold must be the commanded 40 mm/s along that axis only.''',
 'linear_translation: clap, then push the sphere 150 mm along sensor +z, -z, +x, -x, +y, -y\nfor 1 s each (back to the origin in between); hands 150 mm apart; clap off at the end.')
linear_axes('linear_rotation',
 [([0,0,0],[0,0,40],[0,0,0],[W,0,0]), ([0,0,0],[0,0,-40],[0,0,0],[-W,0,0]),
  ([0,0,0],[40,0,0],[0,0,0],[0,W,0]), ([0,0,0],[-40,0,0],[0,0,0],[0,-W,0]),
  ([0,0,0],[0,40,0],[0,0,0],[0,0,-W]), ([0,0,0],[0,-40,0],[0,0,0],[0,0,W])],
 '''linear commandment about each robot axis both ways: 0.1 rad/s x medium 1 x modulation 1 within 2%
Both hands turn 40 deg (beyond the 0.5 rad dead band) for 1 s: roll (about sensor z)
-> robot rotX, pitch (about sensor x) -> rotY, yaw (about sensor y) -> minus rotZ. The
TCP turns about itself: its linear velocity stays ~0.''',
 'linear_rotation: clap, then turn both hands 40 deg in roll +/-, pitch +/-, yaw +/- for 1 s each.')

# ---------- dead band ----------
tr=Trace(5.0, seed=5, noise=0.3)
tr.event('{t: 0.5, clap: {}}')
tr.key(1.0); tr.key(1.5, off=[60,0,0], ease='smooth'); tr.key(2.0, off=[-60,40,0], ease='smooth')
tr.key(2.5, off=[0,-60,80], rpy=[20,0,0], ease='smooth'); tr.key(3.0, off=[50,50,-80], rpy=[0,-20,20], ease='smooth')
tr.key(3.5, off=[-80,-40,40], rpy=[-20,20,-20], ease='smooth'); tr.key(4.0, off=[0,0,0], rpy=[0,0,0], ease='smooth')
tr.event('{t: 4.5, clap: {}}')
tr.write('linear_dead_band','linear_dead_band: engaged, the hands wander up to 80-95 mm and 20 deg from the origin,\nalways inside the dead band (100 mm, 0.5 rad).')
scenario('linear_dead_band','''dead band: engaged hand motion inside the band moves nothing (TCP drift < 0.1 mm)
Engaged from 0.5 s; the sphere wanders inside the +-100 mm / +-0.5 rad dead band.''',
 'linear_dead_band','linear',['tcp_still: {from_s: 0.4, max_mm: 0.1, max_deg: 0.01}','engaged: {from_s: 0.6, to_s: 4.4, value: true}'],[3.0])

# ---------- joint jog ----------
def joint_jog(name, joints):
    T0=1.0; L=3.0
    tr=Trace(T0+L*len(joints)+0.6, seed=31, noise=0.3)
    tr.event('{t: 0.5, clap: {}}')
    exp=[]
    fingers=['{hand: left, finger: index}','{hand: left, finger: middle}','{hand: left, finger: ring}','{hand: left, finger: pinky}','{hand: right, finger: index}','{hand: right, finger: middle}']
    for k,j in enumerate(joints):
        T=T0+L*k
        tr.event('{t: %s, tap: %s}'%(fmt(T), fingers[j-1]))
        tr.key(T+0.3, rpy=[0,0,0]); tr.key(T+0.5, rpy=[40,0,0]); tr.key(T+1.3); tr.key(T+1.5, rpy=[0,0,0])
        tr.key(T+1.6); tr.key(T+1.8, rpy=[-40,0,0]); tr.key(T+2.6); tr.key(T+2.8, rpy=[0,0,0])
        exp.append('joint_jog: {joint: %d, from_s: %s, to_s: %s, direction: positive, min_deg: 5, expect_deg_s: 11.459, tolerance_pct: 2, others_max_deg: 0.1}'%(j,fmt(T+0.7),fmt(T+1.3)))
        exp.append('joint_jog: {joint: %d, from_s: %s, to_s: %s, direction: negative, min_deg: 5, expect_deg_s: -11.459, tolerance_pct: 2, others_max_deg: 0.1}'%(j,fmt(T+2.0),fmt(T+2.6)))
    tr.event('{t: %s, clap: {}}'%fmt(tr.dur-0.3))
    tr.write(name,'%s: clap, then for each joint: tap its finger (left index = joint 1 ...\nright middle = joint 6), tilt both hands 40 deg up for 0.8 s, level, 40 deg down, level.'%name)
    exp+=['joint_range: {}']
    scenario(name,'''joint-by-joint jog of joints %s both ways: tilt up = positive joint motion (ground truth qpos), 0.2 rad/s within 2%%
The tap selects the joint; tilting both hands beyond 0.5 rad jogs it at 0.2 rad/s
(11.459 deg/s) x medium 1 x modulation 1; the sign must match (the thesis' robot had
a sign mismatch). Each window is 0.6 s of full speed (6.9 deg), so min_deg 5 fails a
jog that stalls. Other joints stay put: their stiff axis loops hold them against the
jogged joint's coupling torques to ~1e-4 deg; others_max_deg 0.1 (under 1 mm at the TCP)
fails any second joint that really moves.'''%', '.join(map(str,joints)), name,'joint',exp,[T0+1.0])
joint_jog('joint_jog_123',[1,2,3])
joint_jog('joint_jog_456',[4,5,6])

FING={0:'{hand: left, finger: index}',1:'{hand: left, finger: middle}',2:'{hand: left, finger: ring}',3:'{hand: left, finger: pinky}',
      4:'{hand: right, finger: index}',5:'{hand: right, finger: middle}',6:'{hand: right, finger: ring}',7:'{hand: right, finger: pinky}'}
def taps(tr, t, seq, gap=0.35):
    for f in seq:
        tr.event('{t: %s, tap: %s}'%(fmt(t), FING[f])); t+=gap
    return t

# ---------- menu navigation ----------
tr=Trace(10.0, seed=41, noise=0.3)
t=0.5
tr.event('{t: 0.4, clap: {}}')   # clap at the main menu: ignored, the screen asks for a motion mode
t=taps(tr, 1.0, [0,7, 1,7, 2,7, 3, 1,7, 2,7, 3,7, 7, 4,7, 2])
# in linear commandment: clap, push up, clap, back
tc=t+0.3
tr.event('{t: %s, clap: {}}'%fmt(tc))
tr.key(tc+0.4); tr.key(tc+0.7, off=[0,150,0]); tr.key(tc+1.7); tr.key(tc+2.0, off=[0,0,0])
tr.event('{t: %s, clap: {}}'%fmt(tc+2.3))
taps(tr, tc+2.6, [7])
tr.dur=tc+3.0
tr.write('menu_navigation','menu_navigation: a clap at the main menu (ignored), then taps: Teaching, back, Jog by\njoints, back, Linear, back, Options > Speed, back, Scaling, back, Dimensions, back,\nback, Imitation, back, Linear; there a clap, a push up, a clap and back to main.')
scenario('menu_navigation','''tap navigation to every menu and back from each; nothing moves until a motion mode is engaged
Starts at the main menu; the clap there only raises the notice. The linear jog at the
end proves the menu really put the stack in linear commandment (40 mm/s up).''',
 'menu_navigation','menu',[
 'menu_sequence: {menus: [main, teaching, main, joint, main, linear, main, options, speed, options, scaling, options, dimensions, options, main, imitation, main, linear, main]}',
 'tcp_still: {to_s: %s, max_mm: 0.1}'%fmt(tc),
 'engaged: {to_s: %s, value: false}'%fmt(tc-0.05),
 'tcp_twist: {from_s: %s, to_s: %s, linear_mm_s: [0, 0, 40], tolerance_pct: 2}'%(fmt(tc+0.9),fmt(tc+1.7)),
 'engaged: {from_s: %s, value: false}'%fmt(tc+2.4)],[0.6, 3.9])

# ---------- speed options via the menu ----------
def speed_menu(name, mode, opts, enter, jog_off, rpy, unit_expect, desc):
    tr=Trace(0, seed=51, noise=0.3)
    exp=[]; t=0.5; menus=['main']
    for opt, expect in zip(opts, unit_expect):
        t=taps(tr, t, [3,1,opt,7,7,enter])
        menus+=['options','speed','options','main',mode]
        tc=t+0.2
        tr.event('{t: %s, clap: {}}'%fmt(tc))
        tr.key(tc+0.4); tr.key(tc+0.7, off=jog_off, rpy=rpy); tr.key(tc+1.7); tr.key(tc+2.0, off=[0,0,0], rpy=[0,0,0])
        exp.append(expect(tc+1.0, tc+1.7))
        tr.event('{t: %s, clap: {}}'%fmt(tc+2.3))
        t=taps(tr, tc+2.6, [7]); menus.append('main')
    tr.dur=t+0.2
    tr.write(name, name+': from the main menu set each speed option by taps, enter the mode, clap, jog, clap, back.')
    exp.append('menu_sequence: {menus: [%s]}'%', '.join(menus))
    scenario(name, desc, name, 'menu', exp, [t-2.0])
speed_menu('options_speed_linear','linear',[0,2],2,[0,150,0],[0,0,0],
 [lambda a,b:'tcp_twist: {from_s: %s, to_s: %s, linear_mm_s: [0, 0, 20], tolerance_pct: 2}'%(fmt(a),fmt(b)),
  lambda a,b:'tcp_twist: {from_s: %s, to_s: %s, linear_mm_s: [0, 0, 120], tolerance_pct: 2}'%(fmt(a),fmt(b))],
 '''speed options set by taps, linear: Slow 0.5 and Fast 3 times 40 mm/s within 2% (Medium: linear_translation)''')
speed_menu('options_speed_joint','joint',[0,2],1,[0,0,0],[40,0,0],
 [lambda a,b:'joint_jog: {joint: 1, from_s: %s, to_s: %s, direction: positive, min_deg: 1, expect_deg_s: 5.7296, tolerance_pct: 2}'%(fmt(a),fmt(b)),
  lambda a,b:'joint_jog: {joint: 1, from_s: %s, to_s: %s, direction: positive, min_deg: 1, expect_deg_s: 17.1887, tolerance_pct: 2}'%(fmt(a),fmt(b))],
 '''speed options set by taps, joint jog: Slow 0.5 and Fast 1.5 times 0.2 rad/s within 2% on joint 1''')

# ---------- imitation scaling via the menu ----------
tr=Trace(0, seed=61)
exp=[]; t=0.5; menus=['main']
for opt,f in [(0,0.5),(1,1.0),(2,1.3)]:
    t=taps(tr, t, [3,2,opt,7,7,4]); menus+=['options','scaling','options','main','imitation']
    tc=t+0.2
    tr.event('{t: %s, clap: {}}'%fmt(tc))
    # hands move 60 mm along sensor +x (robot +Y) at 50 mm/s, then back with the clutch
    tr.key(tc+0.4, off=[0,0,0]); tr.key(tc+1.6, off=[60,0,0])
    exp.append('tcp_twist: {from_s: %s, to_s: %s, linear_mm_s: [0, %s, 0], tolerance_pct: 2}'%(fmt(tc+1.0),fmt(tc+1.6),fmt(50*f)))
    tr.event('{t: %s, clap: {}}'%fmt(tc+1.9))
    tr.key(tc+2.0); tr.key(tc+2.3, off=[0,0,0])
    t=taps(tr, tc+2.6, [7]); menus.append('main')
tr.dur=t+0.2
tr.write('imitation_scaling','imitation_scaling: for Precise, Normal, Big: set the scaling by taps, enter imitation,\nclap, move both hands 60 mm right at 50 mm/s, clap, hands back, back to main. No noise, so\nthe mean velocity is the hands\' exactly times the scaling.')
exp.append('menu_sequence: {menus: [%s]}'%', '.join(menus))
scenario('imitation_scaling','''specular imitation scaling set by taps: Precise 0.5, Normal 1.0, Big 1.3 times the hands' 50 mm/s within 2%''','imitation_scaling','menu',exp,[t-2.5])

# ---------- imitation circle with a scroll ----------
R=60.0; tr=Trace(7.6, seed=71, noise=0.1)
tr.event('{t: 0.5, clap: {}}')
def arc(tr, t0, t1, th0, th1, shift):
    n=18
    for i in range(n+1):
        th=th0+(th1-th0)*i/n
        tr.key(t0+(t1-t0)*i/n, off=[R*math.cos(th)-R+shift, R*math.sin(th), 0])
arc(tr, 1.0, 3.0, 0, math.pi, 0)          # A -> B
tr.key(3.5)
tr.event('{t: 3.5, fist: right, until: 4.4}')
tr.key(3.6); tr.key(4.2, off=[0,0,0])      # clutched: hands back from B to A
# the hands rest at A until 4.7: the second arc's first keyframe (t 4.7) is A itself
arc(tr, 4.7, 6.7, math.pi, 2*math.pi, 2*R) # second half, shifted by A - B
tr.key(7.1)
tr.event('{t: 7.3, clap: {}}')
tr.write('imitation_circle','imitation_circle: specular imitation. Clap; the hands trace the upper half of a 60 mm\ncircle in the sensor x-y plane (2 s), pause, close the right fist (clutch) and carry\nthe sphere back to the start, open it, pause, and trace the lower half shifted by the\nclutch, so the robot completes one full circle in its Y-Z plane.')
scenario('imitation_circle','''specular imitation follows a 60 mm circle traced by the hands, with one scroll (right-fist clutch) halfway
The TCP path (MuJoCo site) between 1.0 and 7.1 s must fit a 60 mm circle in the base
Y-Z plane within 3 mm and sweep at least 350 deg; while clutched it stands still
(< 0.1 mm, the dead band's drift bound). The 3 mm is the 2 Hz low-pass filter's doing:
its time constant (80 ms) at the hands' 94 mm/s makes the path lag 7.5 mm behind the
hands, so at each start and stop of an arc the path cuts or runs past the curve by about
7.5^2 / (2 * 60) = 0.5 mm, and its gain at the circle's 0.25 Hz shrinks the radius by
0.5 mm; the 0.1 mm sensor noise and the drives add well under a millimetre. 3 mm (5 %
of the radius) leaves room for these and fails a wrong radius, shape or plane.''','imitation_circle','imitation',[
 'tcp_circle: {from_s: 1.0, to_s: 7.1, plane: yz, radius_mm: 60, tolerance_mm: 3, min_arc_deg: 350}',
 'tcp_still: {from_s: 3.55, to_s: 4.4, max_mm: 0.1}',
 'joint_range: {}','no_contact: {}'],[3.0, 7.2])

# ---------- gripper pick and place ----------
tr=Trace(14.0, seed=81, noise=0.3)
tr.event('{t: 0.5, clap: {}}')
tr.key(1.0); tr.key(1.3, off=[0,-150,150]); tr.key(1.933); tr.key(2.233, off=[0,-150,0]); tr.key(4.3); tr.key(4.6, off=[0,0,0])
tr.event('{t: 4.8, fist: left, until: 6.0}')
tr.key(4.8); tr.key(5.0, rpy=[40,0,0], rpy_side='right'); tr.key(5.6); tr.key(5.8, rpy=[0,0,0], rpy_side='right')
tr.key(6.2); tr.key(6.5, off=[0,150,0]); tr.key(7.3); tr.key(7.6, off=[0,0,0])
tr.key(8.2); tr.key(8.5, off=[0,-150,0]); tr.key(10.0); tr.key(10.3, off=[0,0,0])
tr.event('{t: 10.5, fist: left, until: 11.5}')
tr.key(10.6); tr.key(10.8, rpy=[-40,0,0], rpy_side='right'); tr.key(11.2); tr.key(11.4, rpy=[0,0,0], rpy_side='right')
tr.key(11.7); tr.key(12.0, off=[0,150,0]); tr.key(12.5); tr.key(12.8, off=[0,0,0])
tr.event('{t: 13.2, clap: {}}')
tr.write('gripper_pick','gripper_pick: linear commandment at Fast (120 mm/s). Clap; jog +X 100 mm over the cube and\ndown until the table wall holds the open fingertips beside it; left fist + right hand\ntilted up: grab; lift ~120 mm; lower; left fist + right hand tilted down: release; jog up\naway; clap.')
scenario('gripper_pick','''the gripper picks the box from the table and puts it back (left fist + right tilt, ground truth box height)
The cube is graspable (models/cell_safety.yaml): the space between the open fingers may
enclose it, the fingers keep the 2 mm stop from its sides. The +X push brings the TCP
from x 0.450 to 0.550 m, over the cube's centre (y 0); the push down ends where the
table wall (z 0.22 m) holds the fingertip spheres' centres 13 + 2 mm above it: TCP
0.2525 m, pad tips 15 mm below the cube's top, so the pads close on its upper 15 mm.
The lift runs at full speed from 6.5 s: by 7.0 s the TCP is at least 0.5 s x 120 mm/s
= 60 mm up, so the box must be 60 mm above its start height throughout 7.0..8.2 s (a
box that slipped or was never gripped stays on the table), and end at rest within 2 mm
of its start height (put back and released). Only the pads may touch it; the robot
touches no furniture and no point of it enters a wall or an obstacle.''','gripper_pick','linear',[
 'pick_and_place: {body: box, lift_mm: 60, held_from_s: 7.0, held_to_s: 8.2, rest_tolerance_mm: 2}',
 'joint_range: {}','no_contact: {with: [table, floor, back_wall, cabinet]}',
 'no_contact: {with: [box], allow: [[pad_left, box], [pad_right, box]]}',
 'zone_clearance: {max_penetration_mm: 0}','no_self_contact: {}',
 'joint_speed_max: {factor: 1.01}','tcp_speed_max: {max_mm_s: 255}'],[5.5, 7.8], options={'speed':'fast'})

# ---------- dimension options ----------
def dims(name, opts, segs, desc, tcomment, half=75):
    tr=Trace(0, seed=91, noise=0.3, half=half)
    tr.event('{t: 0.5, clap: {}}')
    exp=[]; T=1.0
    for off,rpy,ev,lin,ang in segs:
        tr.key(T, off=[0,0,0], rpy=[0,0,0]); tr.key(T+0.3, off=off, rpy=rpy); tr.key(T+1.3); tr.key(T+1.6, off=[0,0,0], rpy=[0,0,0])
        if ev: tr.event(ev%(fmt(T-0.2), fmt(T+1.7)))
        exp.append('tcp_twist: {from_s: %s, to_s: %s, linear_mm_s: %s, angular_deg_s: %s, tolerance_pct: 2}'%(fmt(T+0.5),fmt(T+1.3),vec(lin),vec(ang)))
        T+=1.9
    tr.event('{t: %s, clap: {}}'%fmt(T)); tr.dur=T+0.3
    tr.write(name, tcomment)
    scenario(name, desc, name, 'linear', exp, [2.0], options=opts)
dims('options_neglect', {'neglect':'[trans_z, rot_x]'},
 [([0,-150,150],[0,0,40],None,[60,0,0],[0,0,0]), ([150,0,0],[0,0,0],None,[0,60,0],[0,0,0])],
 '''dimension neglect: with TransZ and RotX off, a push toward +X and down with a roll moves along +X only; modulation 1.5 (hands 225 mm apart)''',
 'options_neglect: hands 225 mm apart (modulation 1.5): push +X, down and roll 40 deg; then +Y.', half=112.5)
dims('options_single_lock', {'single_dimension_lock':'true'},
 [([0,-120,150],[0,0,0],'{t: %s, thumb_shift: right, until: %s}',[40,0,0],[0,0,0]),
  ([0,-120,150],[0,0,0],None,[40,0,-40],[0,0,0]),
  ([0,-150,120],[0,0,0],'{t: %s, thumb_shift: right, until: %s}',[0,0,-40],[0,0,0])],
 '''single-dimension lock: with the right thumb shifted only the strongest commanded axis moves (X for 150/120 mm, Z for 120/150 mm)''',
 'options_single_lock: push +X 150 mm and down 120 mm with the right thumb shifted, then the\nsame without it, then +X 120 mm and down 150 mm with the thumb shifted.')
dims('options_plane', {'plane_control':'true'},
 [([130,-120,150],[0,0,40],'{t: %s, thumb_shift: left, until: %s}',[40,40,0],[0,0,0]),
  ([130,-120,150],[0,0,40],None,[40,40,-40],[W,0,0])],
 '''plane control: with the left thumb shifted rotations and the weakest translation are dropped (motion in the X-Y plane)''',
 'options_plane: push +X 150, +Y 130, down 120 mm and roll 40 deg with the left thumb shifted,\nthen the same without it.')

# ---------- clap false positives ----------
tr=Trace(6.5, seed=101, noise=0.3, half=150)
tr.key(0.5); tr.key(0.65, off=[200,0,0]); tr.key(0.8, off=[0,0,0])          # fast, far apart: 1.33 m/s each
tr.key(1.4); tr.key(1.52, half=50); tr.key(1.7); tr.key(1.82, half=150)     # fast approach that stops 100 mm apart
tr.key(2.5); tr.key(4.0, half=10); tr.key(4.3); tr.key(5.0, half=150)        # slow approach to 20 mm: 0.093 m/s each
tr.key(5.2); tr.key(5.5, off=[0,-150,0])                                     # a false engagement would now jog down
tr.write('clap_false_positives','clap_false_positives: no clap in here. Hands 300 mm apart sweep 200 mm sideways in\n0.15 s and back (fast, far apart); dart to 100 mm apart and back; then close slowly to\n20 mm apart over 1.5 s (slow approach) and part; finally push down 150 mm.')
scenario('clap_false_positives','''the two non-claps of the guide (fast motion far apart, slow approach) never engage: the TCP never moves''','clap_false_positives','linear',[
 'engaged: {value: false}','tcp_still: {max_mm: 0.1}'],[4.2])

# ---------- tracking loss ----------
# Both scenarios push along sensor +x (robot +Y). Pushing up (+Z) from the start pose for
# the 156 mm these runs travel drives joint 5 into its upper limit band (2.0 of 2.007 rad
# at 6.9 s), where the joint-limit scaling bends the path: that is not what they test.
tr=Trace(7.0, seed=111, noise=0.3)
tr.event('{t: 0.5, clap: {}}')
tr.key(0.8); tr.key(1.1, off=[150,0,0])
tr.event('{t: 2.5, lost: both, until: 3.5}')
tr.write('tracking_softener','tracking_softener: clap, push right (robot +Y at 40 mm/s), both hands lost for 1 s and\nback still pushing right: the softener ramps the speed back over 2 s.')
scenario('tracking_softener','''tracking loss: zero command while lost; on reacquire the 2 s softener ramps up with no speed peak above the pre-loss speed
Lost 2.5..3.5 s: the TCP stands still (< 0.1 mm, the dead band's drift bound) once the
40 mm/s stop is over (0.15 s). From 3.5 s the softener ramps linearly 0 -> 1 over 2 s,
so the mean TCP velocity over 3.5..5.5 s is half of 40 mm/s (the softener is one of
the speed factors: 2 %); after the ramp it is 40 mm/s again (2 %). softener_no_peak
compares two maxima of the same 40 mm/s command as the axis drives track it; the 1 %
covers their ripple (the pre-loss maximum itself is 40.4 mm/s, 0.9 % above the command).''','tracking_softener','linear',[
 'tcp_still: {from_s: 2.65, to_s: 3.5, max_mm: 0.1}',
 'tcp_twist: {from_s: 3.5, to_s: 5.5, linear_mm_s: [0, 20, 0], tolerance_pct: 2}',
 'softener_no_peak: {pre_from_s: 1.5, pre_to_s: 2.5, post_from_s: 3.5, post_to_s: 7.0, tolerance_pct: 1}',
 'tcp_twist: {from_s: 5.6, to_s: 7.0, linear_mm_s: [0, 40, 0], tolerance_pct: 2}',
 'engaged: {from_s: 0.6, value: true}'],[4.5])
tr=Trace(7.0, seed=112, noise=0.3)
tr.event('{t: 0.5, clap: {}}')
tr.key(0.8); tr.key(1.1, off=[150,0,0])
tr.event('{t: 2.0, lost: both, until: 5.0}')
tr.event('{t: 6.2, clap: {}}')
tr.write('tracking_disengage','tracking_disengage: clap, push right, both hands lost for 3 s, back still pushing right:\nnothing moves until the clap at 6.2 s, which re-engages at the current hand pose.')
scenario('tracking_disengage','''tracking lost longer than 2.5 s disengages: the hands come back and nothing moves until a new clap
Lost 2.0..5.0 s. The TCP moves at 40 mm/s before the loss, then never again: it stops
within 0.2 s and stands still (< 0.1 mm, the dead band's drift bound) although the hands
come back at 5.0 s still 150 mm past the origin; the clap at 6.2 s re-engages at that
pose, so nothing moves after it either. Engagement holds for the first 2.5 s of the
loss (to 4.5 s) and is gone from then until the clap.''','tracking_disengage','linear',[
 'tcp_twist: {from_s: 1.4, to_s: 2.0, linear_mm_s: [0, 40, 0], tolerance_pct: 2}',
 'tcp_still: {from_s: 2.2, max_mm: 0.1}',
 'engaged: {from_s: 0.6, to_s: 4.49, value: true}',
 'engaged: {from_s: 4.51, to_s: 6.15, value: false}',
 'engaged: {from_s: 6.25, value: true}'],[5.5])
