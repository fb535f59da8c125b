"""Study 2 (quadrotor) reference values for tests/studies/quadrotor.rs: closed-loop poles,
2 % settling times and overshoots of the eight published gain sets, on the true loop (the
published numerator kept) and on the study's simplified polynomial, in 40-digit arithmetic
(sympy + mpmath, both pinned in tools/requirements.txt). Run: python tools/ref_quadrotor_check.py
The printed values were pasted into the tests as literals."""
import sympy as sp, mpmath as mp
mp.mp.dps = 40
s=sp.symbols('s')
NX=[-4.6722,-93.3168,-393.0584]; NY=[4.6232,92.3368,388.9424]
DC=[1,30,284,840,0]; DP=[1,20,84,0]
sets=[("X+OZ+",(1000,500,-60),NX,DC),("X-OZ+",(3000,750,900),NX,DC),("Y+OZ+",(5000,10,700),NY,DC),("Y-OZ+",(6000,5,3000),NY,DC),
("X+OY+",(160,40,8500),NY,DP),("X-OY+",(500,10,4800),NY,DP),("X-OY-",(1000,20,9000),NY,DP),("X+OY-",(1250,50,250),NY,DP)]
def P(c): return sp.Poly([sp.Rational(str(x)) for x in c], s)
def step_metrics(num, den):
    # T = num/den; step response y = L^-1 [T/s]
    num=sp.Poly(num,s); den=sp.Poly(den,s)
    yf = num.eval(0)/den.eval(0)
    # direct term
    q, rem = sp.div(num, den)
    d = q.as_expr()  # constant if biproper
    roots = mp.polyroots([mp.mpf(str(c)) for c in den.all_coeffs()], maxsteps=500, extraprec=500)
    dden = den.diff(s)
    # y(t) = yf + sum_i num(p)/(p*den'(p)) e^{pt}   (simple poles)
    ca = [mp.mpf(str(c)) for c in num.all_coeffs()]; cd=[mp.mpf(str(c)) for c in dden.all_coeffs()]
    res = [(p, mp.polyval(ca,p)/(p*mp.polyval(cd,p))) for p in roots]
    yf = mp.mpf(str(sp.N(yf,40)))
    def y(t): return yf + mp.re(sum(r*mp.e**(p*t) for p,r in res))
    slow = min(-mp.re(p) for p in roots); 
    T = 12/slow
    # log grid from 1e-7 to T
    ts=[mp.mpf(0)]+[mp.mpf(10)**(mp.mpf(-7)+ (mp.log10(T)+7)*k/200000) for k in range(200001)]
    band=mp.mpf('0.02')*abs(yf)
    last=None; peak=mp.mpf(0)
    prev_in=None
    for i,t in enumerate(ts):
        v=y(t); peak=max(peak,v)
        if abs(v-yf)>band: last=i
    if last is None: ts_=0
    else:
        a,b=ts[last],ts[last+1]
        f=lambda t: abs(y(t)-yf)-band
        for _ in range(80):
            m=(a+b)/2
            if f(m)>0: a=m
            else: b=m
        ts_=b
    os_=max(0,(peak-yf)/abs(yf)*100)
    return float(ts_), float(os_), [complex(p) for p in roots]
for name,k,N,D in sets:
    kp,ki,kd=[sp.Rational(x) for x in k]
    C=kd*s**2+kp*s+ki
    for label,Nn in (("true",P(N)),("simp",sp.Poly(1,s))):
        num=Nn*sp.Poly(C,s); den=P(D)*sp.Poly(s,s)+num
        roots=mp.polyroots([mp.mpf(str(c)) for c in den.all_coeffs()],maxsteps=500,extraprec=500)
        rm=max(mp.re(r) for r in roots)
        if rm<0:
            ts_,os_,_=step_metrics(num.as_expr(),den.as_expr())
            print(name,label,"rightmost %.6f"%rm,"settling %.6g"%ts_,"overshoot %.4f"%os_)
        else:
            print(name,label,"rightmost %.6f"%rm,"UNSTABLE")
