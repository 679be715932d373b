// bench/prototypes: the float ADRC order-2 forms measured for docs/controllers.md
// ("Keeping the digits"). Build and run on the host:
//   g++ -O2 -std=c++17 bench/prototypes/float_adrc2_forms.cpp -o /tmp/f2 && /tmp/f2
#include <cmath>
#include <cstdio>
#include <initializer_list>
struct Plant2 { double a00,a01,a10,a11,b0,b1, x0=0,x1=0; double y() const { return x0; } void adv(double u){ double n0=a00*x0+a01*x1+b0*u; double n1=a10*x0+a11*x1+b1*u; x0=n0; x1=n1; } };
template <typename T, int Mode>  // 0 plain, 1 dev + kahan f, 2 dev + kahan f and v
struct A2 {
  T h, h2, g0, g1, l0, l1, l2, kr, kd, kf, om;
  T x0=0, v=0, f=0, cv=0, cf=0, u=0, z=0, yp=0;
  void init(double wc, double wo, double b0, double hd) {
    const double beta = std::exp(-wo*hd), q=(1-beta)/hd, om1 = 1-beta;
    h=T(hd); h2=T(hd*hd/2); g0=T(b0*hd*hd/2); g1=T(b0*hd);
    l0=T(om1*(1+beta+beta*beta)); l1=T(1.5*q*om1*(1+beta)); l2=T(q*q*om1);
    kr=T(wc*wc/b0); kd=T(2*wc/b0); kf=T(1/b0); om=T(1-om1*(1+beta+beta*beta));
  }
  static void kadd(T& s, T& c, T d) { T y = d - c; T t = s + y; c = (t - s) - y; s = t; }
  T step(T r, T y) {
    if (Mode == 0) {
      const T p0 = x0 + h*v + h2*f + g0*u; const T p1 = v + h*f + g1*u; const T e = y - p0;
      x0 = p0 + l0*e; v = p1 + l1*e; f = f + l2*e; u = kr*(r-x0) - kd*v - kf*f; return u;
    }
    const T q = z + (yp - y) + h*v + h2*f + g0*u;  // p0 - y
    const T dv = h*f + g1*u - l1*q;
    z = om * q; yp = y;
    if (Mode == 2) kadd(v, cv, dv); else v = v + dv;
    kadd(f, cf, -l2*q);
    u = kr*((r-y)-z) - kd*v - kf*f; return u;
  }
};
int main() {
  const double tset=5, gg=10, b0=1, wc=6/tset, wo=gg*wc;
  for (double h : {1e-3, 1e-4, 5e-5, 2e-5, 1e-5, 1e-5/1.2}) {
    const long n = long(15.0/h);
    // plant K/(T s+1)^2 K=T=1 exact ZOH of [[0,1],[-1,-2]]
    auto mk = [&](){ Plant2 p; // exact: for double pole at -1
      double e=std::exp(-h); p.a00=e*(1+h); p.a01=e*h; p.a10=-e*h; p.a11=e*(1-h); p.b0=1-e*(1+h); p.b1=e*h; return p; };
    A2<double,0> ref; ref.init(wc,wo,b0,h); A2<float,0> m0; m0.init(wc,wo,b0,h); A2<float,1> m1; m1.init(wc,wo,b0,h); A2<float,2> m2; m2.init(wc,wo,b0,h);
    Plant2 pr=mk(), p0=mk(), p1=mk(), p2=mk(); double w[3]={0,0,0}, en[3]={0,0,0};
    for (long k=0;k<n;++k){ pr.adv(ref.step(1.0,pr.y())); p0.adv(m0.step(1.f,float(p0.y()))); p1.adv(m1.step(1.f,float(p1.y()))); p2.adv(m2.step(1.f,float(p2.y())));
      double d[3]={std::fabs(p0.y()-pr.y()),std::fabs(p1.y()-pr.y()),std::fabs(p2.y()-pr.y())}; for(int i=0;i<3;++i){w[i]=std::fmax(w[i],d[i]); en[i]=d[i];} }
    std::printf("h %-8g wo h %-8.2g plain %.2e (end %.2e) dev+kf %.2e (%.2e) dev+kf+kv %.2e (%.2e)\n", h, wo*h, w[0],en[0],w[1],en[1],w[2],en[2]);
  }
}
