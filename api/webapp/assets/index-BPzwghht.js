var sc,Vt,yg,Vr,_d,Sg,Mg,Pc,Ml,sa,bg,ff,th,nh,Ol={},kl=[],Z0=/acit|ex(?:s|g|n|p|$)|rph|grid|ows|mnc|ntw|ine[ch]|zoo|^ord|itera/i,oc=Array.isArray;function Sr(i,e){for(var t in e)i[t]=e[t];return i}function df(i){i&&i.parentNode&&i.parentNode.removeChild(i)}function j0(i,e,t){var n,r,s,o={};for(s in e)s=="key"?n=e[s]:s=="ref"?r=e[s]:o[s]=e[s];if(arguments.length>2&&(o.children=arguments.length>3?sc.call(arguments,2):t),typeof i=="function"&&i.defaultProps!=null)for(s in i.defaultProps)o[s]===void 0&&(o[s]=i.defaultProps[s]);return bl(i,o,n,r,null)}function bl(i,e,t,n,r){var s={type:i,props:e,key:t,ref:n,__k:null,__:null,__b:0,__e:null,__c:null,constructor:void 0,__v:r??++yg,__i:-1,__u:0};return r==null&&Vt.vnode!=null&&Vt.vnode(s),s}function or(i){return i.children}function El(i,e){this.props=i,this.context=e}function xs(i,e){if(e==null)return i.__?xs(i.__,i.__i+1):null;for(var t;e<i.__k.length;e++)if((t=i.__k[e])!=null&&t.__e!=null)return t.__e;return typeof i.type=="function"?xs(i):null}function J0(i){if(i.__P&&i.__d){var e=i.__v,t=e.__e,n=[],r=[],s=Sr({},e);s.__v=e.__v+1,Vt.vnode&&Vt.vnode(s),pf(i.__P,s,e,i.__n,i.__P.namespaceURI,32&e.__u?[t]:null,n,t??xs(e),!!(32&e.__u),r),s.__v=e.__v,s.__.__k[s.__i]=s,Rg(n,s,r),e.__e=e.__=null,s.__e!=t&&Eg(s)}}function Eg(i){if((i=i.__)!=null&&i.__c!=null)return i.__e=i.__c.base=null,i.__k.some(function(e){if(e!=null&&e.__e!=null)return i.__e=i.__c.base=e.__e}),Eg(i)}function vd(i){(!i.__d&&(i.__d=!0)&&Vr.push(i)&&!Bl.__r++||_d!=Vt.debounceRendering)&&((_d=Vt.debounceRendering)||Sg)(Bl)}function Bl(){try{for(var i,e=1;Vr.length;)Vr.length>e&&Vr.sort(Mg),i=Vr.shift(),e=Vr.length,J0(i)}finally{Vr.length=Bl.__r=0}}function wg(i,e,t,n,r,s,o,a,c,l,h){var d,f,p,_,b,g,v=n&&n.__k||kl,S=e.length;for(c=Q0(t,e,v,c,S),d=0;d<S;d++)(p=t.__k[d])!=null&&(f=p.__i!=-1&&v[p.__i]||Ol,p.__i=d,g=pf(i,p,f,r,s,o,a,c,l,h),_=p.__e,p.ref&&f.ref!=p.ref&&(f.ref&&mf(f.ref,null,p),h.push(p.ref,p.__c||_,p)),b==null&&_!=null&&(b=_),4&p.__u?(c=Tg(p,c,i),f.__e&&(f.__e=null)):typeof p.type=="function"&&g!==void 0?c=g:_&&(c=_.nextSibling),p.__u&=-7);return t.__e=b,c}function Q0(i,e,t,n,r){var s,o,a,c,l,h=t.length,d=h,f=0;for(i.__k=new Array(r),s=0;s<r;s++)(o=e[s])!=null&&typeof o!="boolean"&&typeof o!="function"?(typeof o=="string"||typeof o=="number"||typeof o=="bigint"||o.constructor==String?o=i.__k[s]=bl(null,o,null,null,null):oc(o)?o=i.__k[s]=bl(or,{children:o},null,null,null):o.constructor===void 0&&o.__b>0?o=i.__k[s]=bl(o.type,o.props,o.key,o.ref?o.ref:null,o.__v):i.__k[s]=o,c=s+f,o.__=i,o.__b=i.__b+1,a=null,(l=o.__i=ev(o,t,c,d))!=-1&&(d--,(a=t[l])&&(a.__u|=2)),a==null||a.__v==null?(l==-1&&(r>h?f--:r<h&&f++),typeof o.type!="function"&&(o.__u|=4)):l!=c&&(l==c-1?f--:l==c+1?f++:(l>c?f--:f++,o.__u|=4))):i.__k[s]=null;if(d)for(s=0;s<h;s++)(a=t[s])!=null&&(2&a.__u)==0&&(a.__e==n&&(n=xs(a)),Pg(a,a));return n}function Tg(i,e,t){var n,r;if(typeof i.type=="function"){for(n=i.__k,r=0;n&&r<n.length;r++)n[r]&&(n[r].__=i,e=Tg(n[r],e,t));return e}i.__e!=e&&(e&&i.type&&!e.parentNode&&(e=xs(i)),e=t.insertBefore(i.__e,e||null));do e=e&&e.nextSibling;while(e!=null&&e.nodeType==8);return e}function ev(i,e,t,n){var r,s,o,a=i.key,c=i.type,l=e[t],h=l!=null&&(2&l.__u)==0;if(l===null&&a==null||h&&a==l.key&&c==l.type)return t;if(n>(h?1:0)){for(r=t-1,s=t+1;r>=0||s<e.length;)if((l=e[o=r>=0?r--:s++])!=null&&(2&l.__u)==0&&a==l.key&&c==l.type)return o}return-1}function xd(i,e,t){e[0]=="-"?i.setProperty(e,t??""):i[e]=t==null?"":typeof t!="number"||Z0.test(e)?t:t+"px"}function Ra(i,e,t,n,r){var s,o;e:if(e=="style")if(typeof t=="string")i.style.cssText=t;else{if(typeof n=="string"&&(i.style.cssText=n=""),n)for(e in n)t&&e in t||xd(i.style,e,"");if(t)for(e in t)n&&t[e]==n[e]||xd(i.style,e,t[e])}else if(e[0]=="o"&&e[1]=="n")s=e!=(e=e.replace(bg,"$1")),o=e.toLowerCase(),e=o in i||e=="onFocusOut"||e=="onFocusIn"?o.slice(2):e.slice(2),i.l||(i.l={}),i.l[e+s]=t,t?n?t[sa]=n[sa]:(t[sa]=ff,i.addEventListener(e,s?nh:th,s)):i.removeEventListener(e,s?nh:th,s);else{if(r=="http://www.w3.org/2000/svg")e=e.replace(/xlink(H|:h)/,"h").replace(/sName$/,"s");else if(e!="width"&&e!="height"&&e!="href"&&e!="list"&&e!="form"&&e!="tabIndex"&&e!="download"&&e!="rowSpan"&&e!="colSpan"&&e!="role"&&e!="popover"&&e in i)try{i[e]=t??"";break e}catch{}typeof t=="function"||(t==null||t===!1&&e[4]!="-"?i.removeAttribute(e):i.setAttribute(e,e=="popover"&&t==1?"":t))}}function yd(i){return function(e){if(this.l){var t=this.l[e.type+i];if(e[Ml]==null)e[Ml]=ff++;else if(e[Ml]<t[sa])return;return t(Vt.event?Vt.event(e):e)}}}function pf(i,e,t,n,r,s,o,a,c,l){var h,d,f,p,_,b,g,v,S,M,E,C,A,m,T,O,D=e.type;if(e.constructor!==void 0)return null;128&t.__u&&(c=!!(32&t.__u),s=[a=e.__e=t.__e]),(h=Vt.__b)&&h(e);e:if(typeof D=="function"){d=o.length;try{if(S=e.props,M=D.prototype&&D.prototype.render,E=(h=D.contextType)&&n[h.__c],C=h?E?E.props.value:h.__:n,t.__c?v=(f=e.__c=t.__c).__=f.__E:(M?e.__c=f=new D(S,C):(e.__c=f=new El(S,C),f.constructor=D,f.render=nv),E&&E.sub(f),f.state||(f.state={}),f.__n=n,p=f.__d=!0,f.__h=[],f._sb=[]),M&&f.__s==null&&(f.__s=f.state),M&&D.getDerivedStateFromProps!=null&&(f.__s==f.state&&(f.__s=Sr({},f.__s)),Sr(f.__s,D.getDerivedStateFromProps(S,f.__s))),_=f.props,b=f.state,f.__v=e,p)M&&D.getDerivedStateFromProps==null&&f.componentWillMount!=null&&f.componentWillMount(),M&&f.componentDidMount!=null&&f.__h.push(f.componentDidMount);else{if(M&&D.getDerivedStateFromProps==null&&S!==_&&f.componentWillReceiveProps!=null&&f.componentWillReceiveProps(S,C),e.__v==t.__v||!f.__e&&f.shouldComponentUpdate!=null&&f.shouldComponentUpdate(S,f.__s,C)===!1){e.__v!=t.__v&&(f.props=S,f.state=f.__s,f.__d=!1),e.__e=t.__e,e.__k=t.__k,e.__k.some(function(F){F&&(F.__=e)}),kl.push.apply(f.__h,f._sb),f._sb=[],f.__h.length&&o.push(f),a=xs(t);break e}f.componentWillUpdate!=null&&f.componentWillUpdate(S,f.__s,C),M&&f.componentDidUpdate!=null&&f.__h.push(function(){f.componentDidUpdate(_,b,g)})}if(f.context=C,f.props=S,f.__P=i,f.__e=!1,A=Vt.__r,m=0,M)f.state=f.__s,f.__d=!1,A&&A(e),h=f.render(f.props,f.state,f.context),kl.push.apply(f.__h,f._sb),f._sb=[];else do f.__d=!1,A&&A(e),h=f.render(f.props,f.state,f.context),f.state=f.__s;while(f.__d&&++m<25);f.state=f.__s,f.getChildContext!=null&&(n=Sr(Sr({},n),f.getChildContext())),M&&!p&&f.getSnapshotBeforeUpdate!=null&&(g=f.getSnapshotBeforeUpdate(_,b)),T=h!=null&&h.type===or&&h.key==null?Cg(h.props.children):h,a=wg(i,oc(T)?T:[T],e,t,n,r,s,o,a,c,l),f.base=e.__e,e.__u&=-161,f.__h.length&&o.push(f),v&&(f.__E=f.__=null)}catch(F){if(o.length=d,e.__v=null,c||s!=null){if(F.then){for(e.__u|=c?160:128;a&&a.nodeType==8&&a.nextSibling;)a=a.nextSibling;s!=null&&(s[s.indexOf(a)]=null),e.__e=a}else if(s!=null)for(O=s.length;O--;)df(s[O])}else e.__e=t.__e;e.__k==null&&(e.__k=t.__k||[]),F.then||Ag(e),Vt.__e(F,e,t)}}else s==null&&e.__v==t.__v?(e.__k=t.__k,e.__e=t.__e):a=e.__e=tv(t.__e,e,t,n,r,s,o,c,l);return(h=Vt.diffed)&&h(e),128&e.__u?void 0:a}function Ag(i){i&&(i.__c&&(i.__c.__e=!0),i.__k&&i.__k.some(Ag))}function Rg(i,e,t){for(var n=0;n<t.length;n++)mf(t[n],t[++n],t[++n]);Vt.__c&&Vt.__c(e,i),i.some(function(r){try{i=r.__h,r.__h=[],i.some(function(s){s.call(r)})}catch(s){Vt.__e(s,r.__v)}})}function Cg(i){return typeof i!="object"||i==null||i.__b>0?i:oc(i)?i.map(Cg):i.constructor!==void 0?null:Sr({},i)}function tv(i,e,t,n,r,s,o,a,c){var l,h,d,f,p,_,b,g=t.props||Ol,v=e.props,S=e.type;if(S=="svg"?r="http://www.w3.org/2000/svg":S=="math"?r="http://www.w3.org/1998/Math/MathML":r||(r="http://www.w3.org/1999/xhtml"),s!=null){for(l=0;l<s.length;l++)if((p=s[l])&&"setAttribute"in p==!!S&&(S?p.localName==S:p.nodeType==3)){i=p,s[l]=null;break}}if(i==null){if(S==null)return document.createTextNode(v);i=document.createElementNS(r,S,v.is&&v),a&&(Vt.__m&&Vt.__m(e,s),a=!1),s=null}if(S==null)g===v||a&&i.data==v||(i.data=v);else{if(s=S=="textarea"&&v.defaultValue!=null?null:s&&sc.call(i.childNodes),!a&&s!=null)for(g={},l=0;l<i.attributes.length;l++)g[(p=i.attributes[l]).name]=p.value;for(l in g)p=g[l],l=="dangerouslySetInnerHTML"?d=p:l=="children"||l in v||l=="value"&&"defaultValue"in v||l=="checked"&&"defaultChecked"in v||Ra(i,l,null,p,r);for(l in v)p=v[l],l=="children"?f=p:l=="dangerouslySetInnerHTML"?h=p:l=="value"?_=p:l=="checked"?b=p:a&&typeof p!="function"||g[l]===p||Ra(i,l,p,g[l],r);if(h)a||d&&(h.__html==d.__html||h.__html==i.innerHTML)||(i.innerHTML=h.__html),e.__k=[];else if(d&&(i.innerHTML=""),wg(e.type=="template"?i.content:i,oc(f)?f:[f],e,t,n,S=="foreignObject"?"http://www.w3.org/1999/xhtml":r,s,o,s?s[0]:t.__k&&xs(t,0),a,c),s!=null)for(l=s.length;l--;)df(s[l]);a&&S!="textarea"||(l="value",S=="progress"&&_==null?i.removeAttribute("value"):_!=null&&(_!==i[l]||S=="progress"&&!_||S=="option"&&_!=g[l])&&Ra(i,l,_,g[l],r),l="checked",b!=null&&b!=i[l]&&Ra(i,l,b,g[l],r))}return i}function mf(i,e,t){try{if(typeof i=="function"){var n=typeof i.__u=="function";n&&i.__u(),n&&e==null||(i.__u=i(e))}else i.current=e}catch(r){Vt.__e(r,t)}}function Pg(i,e,t){var n,r;if(Vt.unmount&&Vt.unmount(i),(n=i.ref)&&(n.current&&n.current!=i.__e||mf(n,null,e)),(n=i.__c)!=null){if(n.componentWillUnmount)try{n.componentWillUnmount()}catch(s){Vt.__e(s,e)}n.base=n.__P=n.__n=null}if(n=i.__k)for(r=0;r<n.length;r++)n[r]&&Pg(n[r],e,t||typeof i.type!="function");t||df(i.__e),i.__c=i.__=i.__e=void 0}function nv(i,e,t){return this.constructor(i,t)}function iv(i,e,t){var n,r,s,o;e==document&&(e=document.documentElement),Vt.__&&Vt.__(i,e),r=(n=!1)?null:e.__k,s=[],o=[],pf(e,i=e.__k=j0(or,null,[i]),r||Ol,Ol,e.namespaceURI,r?null:e.firstChild?sc.call(e.childNodes):null,s,r?r.__e:e.firstChild,n,o),Rg(s,i,o),i.props.children=null}sc=kl.slice,Vt={__e:function(i,e,t,n){for(var r,s,o;e=e.__;)if((r=e.__c)&&!r.__)try{if((s=r.constructor)&&s.getDerivedStateFromError!=null&&(r.setState(s.getDerivedStateFromError(i)),o=r.__d),r.componentDidCatch!=null&&(r.componentDidCatch(i,n||{}),o=r.__d),o)return r.__E=r}catch(a){i=a}throw i}},yg=0,El.prototype.setState=function(i,e){var t;t=this.__s!=null&&this.__s!=this.state?this.__s:this.__s=Sr({},this.state),typeof i=="function"&&(i=i(Sr({},t),this.props)),i&&Sr(t,i),i!=null&&this.__v&&(e&&this._sb.push(e),vd(this))},El.prototype.forceUpdate=function(i){this.__v&&(this.__e=!0,i&&this.__h.push(i),vd(this))},El.prototype.render=or,Vr=[],Sg=typeof Promise=="function"?Promise.prototype.then.bind(Promise.resolve()):setTimeout,Mg=function(i,e){return i.__v.__b-e.__v.__b},Bl.__r=0,Pc=Math.random().toString(8),Ml="__d"+Pc,sa="__a"+Pc,bg=/(PointerCapture)$|Capture$/i,ff=0,th=yd(!1),nh=yd(!0);var rv=0;function R(i,e,t,n,r,s){e||(e={});var o,a,c=e;if("ref"in c)for(a in c={},e)a=="ref"?o=e[a]:c[a]=e[a];var l={type:i,props:c,key:t,ref:o,__k:null,__:null,__b:0,__e:null,__c:null,constructor:void 0,__v:--rv,__i:-1,__u:0,__source:r,__self:s};if(typeof i=="function"&&(o=i.defaultProps))for(a in o)c[a]===void 0&&(c[a]=o[a]);return Vt.vnode&&Vt.vnode(l),l}var ua,mn,Lc,Sd,zl=0,Lg=[],Sn=Vt,Md=Sn.__b,bd=Sn.__r,Ed=Sn.diffed,wd=Sn.__c,Td=Sn.unmount,Ad=Sn.__;function gf(i,e){Sn.__h&&Sn.__h(mn,i,zl||e),zl=0;var t=mn.__H||(mn.__H={__:[],__h:[]});return i>=t.__.length&&t.__.push({}),t.__[i]}function vt(i){return zl=1,sv(Ig,i)}function sv(i,e,t){var n=gf(ua++,2);if(n.t=i,!n.__c&&(n.__=[Ig(void 0,e),function(a){var c=n.__N?n.__N[0]:n.__[0],l=n.t(c,a);c!==l&&(n.__N=[l,n.__[1]],n.__c.setState({}))}],n.__c=mn,!mn.__f)){var r=function(a,c,l){if(!n.__c.__H)return!0;var h=!1,d=n.__c.props!==a;if(n.__c.__H.__.some(function(p){if(p.__N){h=!0;var _=p.__[0];p.__=p.__N,p.__N=void 0,_!==p.__[0]&&(d=!0)}}),s){var f=s.call(this,a,c,l);return h?f||d:f}return!h||d};mn.__f=!0;var s=mn.shouldComponentUpdate,o=mn.componentWillUpdate;mn.componentWillUpdate=function(a,c,l){if(this.__e){var h=s;s=void 0,r(a,c,l),s=h}o&&o.call(this,a,c,l)},mn.shouldComponentUpdate=r}return n.__N||n.__}function un(i,e){var t=gf(ua++,3);!Sn.__s&&Dg(t.__H,e)&&(t.__=i,t.u=e,mn.__H.__h.push(t))}function si(i){return zl=5,Xr(function(){return{current:i}},[])}function Xr(i,e){var t=gf(ua++,7);return Dg(t.__H,e)&&(t.__=i(),t.__H=e,t.__h=i),t.__}function ov(){for(var i;i=Lg.shift();){var e=i.__H;if(i.__P&&e)try{e.__h.some(wl),e.__h.some(ih),e.__h=[]}catch(t){e.__h=[],Sn.__e(t,i.__v)}}}Sn.__b=function(i){mn=null,Md&&Md(i)},Sn.__=function(i,e){i&&e.__k&&e.__k.__m&&(i.__m=e.__k.__m),Ad&&Ad(i,e)},Sn.__r=function(i){bd&&bd(i),ua=0;var e=(mn=i.__c).__H;e&&(Lc===mn?(e.__h=[],mn.__h=[],e.__.some(function(t){t.__N&&(t.__=t.__N),t.u=t.__N=void 0})):(e.__h.some(wl),e.__h.some(ih),e.__h=[],ua=0)),Lc=mn},Sn.diffed=function(i){Ed&&Ed(i);var e=i.__c;e&&e.__H&&(e.__H.__h.length&&(Lg.push(e)!==1&&Sd===Sn.requestAnimationFrame||((Sd=Sn.requestAnimationFrame)||av)(ov)),e.__H.__.some(function(t){t.u&&(t.__H=t.u,t.u=void 0)})),Lc=mn=null},Sn.__c=function(i,e){e.some(function(t){try{t.__h.some(wl),t.__h=t.__h.filter(function(n){return!n.__||ih(n)})}catch(n){e.some(function(r){r.__h&&(r.__h=[])}),e=[],Sn.__e(n,t.__v)}}),wd&&wd(i,e)},Sn.unmount=function(i){Td&&Td(i);var e,t=i.__c;t&&t.__H&&(t.__H.__.some(function(n){try{wl(n)}catch(r){e=r}}),t.__H=void 0,e&&Sn.__e(e,t.__v))};var Rd=typeof requestAnimationFrame=="function";function av(i){var e,t=function(){clearTimeout(n),Rd&&cancelAnimationFrame(e),setTimeout(i)},n=setTimeout(t,35);Rd&&(e=requestAnimationFrame(t))}function wl(i){var e=mn,t=i.__c;typeof t=="function"&&(i.__c=void 0,t()),mn=e}function ih(i){var e=mn;i.__c=i.__(),mn=e}function Dg(i,e){return!i||i.length!==e.length||e.some(function(t,n){return t!==i[n]})}function Ig(i,e){return typeof e=="function"?e(i):e}class Ri extends Error{constructor(e,t,n,r={}){super(n||t||`HTTP ${e}`),this.status=e,this.title=t,this.detail=n,this.problem=r}status;title;detail;problem;get errors(){return Array.isArray(this.problem.errors)?this.problem.errors:[]}get report(){return this.problem.report}get isConflict(){return this.status===412||this.status===409}static async from(e){let t={};const n=e.headers.get("content-type")??"";try{n.includes("json")?t=await e.json():t={detail:(await e.text()).slice(0,500)}}catch{}const r=typeof t.title=="string"?t.title:lv(e.status);let s=typeof t.detail=="string"?t.detail:"";return!s&&e.status===428&&(s="the service requires If-Match on this request"),new Ri(e.status,r,s||r,t)}}function lv(i){return{401:"Unauthorized",403:"Forbidden",404:"Not found",409:"Conflict",412:"Precondition failed",413:"Request body too large",422:"Invalid request",428:"If-Match required",429:"Too many requests",500:"Server error",503:"Service unavailable"}[i]??`HTTP ${i}`}const Dc=(i,e)=>new Promise((t,n)=>{const r=setTimeout(t,i);e?.addEventListener("abort",()=>{clearTimeout(r),n(new DOMException("aborted","AbortError"))},{once:!0})});function cv(i,e=Date.now()){if(!i)return null;const t=Number(i.trim());if(Number.isFinite(t))return Math.max(0,t);const n=Date.parse(i);return Number.isFinite(n)?Math.max(0,(n-e)/1e3):null}class Ng{constructor(e,t=""){this.key=e,this.base=t}key;base;onBusy=null;headers(e={}){return{Authorization:`Bearer ${this.key}`,Accept:"application/json, application/problem+json",...e}}async request(e,t,n={}){const r=n.retries??4;for(let s=0;;s++){const o=this.headers();n.body!==void 0&&(o["Content-Type"]="application/json"),n.ifMatch&&(o["If-Match"]=n.ifMatch);let a;try{a=await fetch(this.base+t,{method:e,headers:o,body:n.body===void 0?void 0:JSON.stringify(n.body),signal:n.signal,cache:"no-store"})}catch(l){if(l.name==="AbortError")throw l;if(s<Math.min(r,2)){await Dc(500*(s+1),n.signal);continue}throw new Ri(0,"Network error",`the service did not answer (${l.message})`)}if((a.status===503||a.status===429)&&s<r){const l=Math.min(30,cv(a.headers.get("Retry-After"))??2**s);this.onBusy?.(l,s+1),await a.body?.cancel().catch(()=>{}),await Dc(l*1e3,n.signal);continue}if(!a.ok)throw await Ri.from(a);let c=null;return a.status!==204&&(c=(a.headers.get("content-type")??"").includes("json")?await a.json():await a.text()),{data:c,etag:a.headers.get("ETag"),location:a.headers.get("Location"),status:a.status,headers:a.headers}}}get(e,t){return this.request("GET",e,t)}post(e,t,n){return this.request("POST",e,{...n,body:t})}async listRides(){const e=[];let t=0;for(;t!==null&&e.length<1e4;){const n=await this.get(`/v1/rides?limit=200&offset=${t}`);e.push(...n.data.items),t=n.data.next_offset??null}return e}getRide(e){return this.get(`/v1/rides/${encodeURIComponent(e)}`)}createRide(e){return this.post("/v1/rides",e)}updateRide(e,t,n){if(!n)throw new Ri(428,"If-Match required","no ETag for this ride: reload it");return this.request("PUT",`/v1/rides/${encodeURIComponent(e)}`,{body:t,ifMatch:n})}deleteRide(e,t){if(!t)throw new Ri(428,"If-Match required","no ETag for this ride: reload it");return this.request("DELETE",`/v1/rides/${encodeURIComponent(e)}`,{ifMatch:t})}listRigs(){return this.get("/v1/rigs")}getRig(e){return this.get(`/v1/rigs/${encodeURIComponent(e)}`)}createRig(e){return this.post("/v1/rigs",e)}schema(e){return this.get(`/v1/schemas/${e}`)}analysis(e,t,n){return this.request("POST",`/v1/analysis/${e}`,{body:t,signal:n,retries:1})}compile(e){return this.post(`/v1/rides/${encodeURIComponent(e)}/compile`)}workspace(e,t){return this.post(`/v1/rigs/${encodeURIComponent(e)}/workspace`,t)}job(e,t){return this.get(`/v1/jobs/${encodeURIComponent(e)}`,{signal:t})}jobs(e){return this.get(`/v1/jobs?${e}`)}cancelJob(e){return this.request("DELETE",`/v1/jobs/${encodeURIComponent(e)}`)}async waitJob(e,t,n,r=150){for(;;){const s=(await this.job(e,n)).data;if(t(s),s.state==="succeeded"||s.state==="failed"||s.state==="cancelled")return s;await Dc(r,n)}}}const Ic={KEY:"vss.apiKey",get(){try{return sessionStorage.getItem(this.KEY)}catch{return null}},set(i){sessionStorage.setItem(this.KEY,i)},clear(){sessionStorage.removeItem(this.KEY)}},ao=Math.PI/180;function Ug(i,e,t){const n=i*ao,r=e*ao,s=t*ao,o=Math.cos(n),a=Math.sin(n),c=Math.cos(r),l=Math.sin(r),h=Math.cos(s),d=Math.sin(s);return[o*c,o*l*d-a*h,o*l*h+a*d,a*c,a*l*d+o*h,a*l*h-o*d,-l,c*d,c*h]}function uv(i){const e=Math.max(-1,Math.min(1,-i[6])),t=Math.asin(e);let n,r;return Math.abs(e)<1-1e-12?(n=Math.atan2(i[3],i[0]),r=Math.atan2(i[7],i[8])):(r=0,n=Math.atan2(-i[1],i[4])),[n/ao,t/ao,r/ao]}function hv(i){const[e,t,n,r,s,o,a,c,l]=i,h=e+s+l;let d,f,p,_;if(h>0){const b=.5/Math.sqrt(h+1);_=.25/b,d=(c-o)*b,f=(n-a)*b,p=(r-t)*b}else if(e>s&&e>l){const b=2*Math.sqrt(1+e-s-l);_=(c-o)/b,d=.25*b,f=(t+r)/b,p=(n+a)/b}else if(s>l){const b=2*Math.sqrt(1+s-e-l);_=(n-a)/b,d=(t+r)/b,f=.25*b,p=(o+c)/b}else{const b=2*Math.sqrt(1+l-e-s);_=(r-t)/b,d=(n+a)/b,f=(o+c)/b,p=.25*b}return[d,f,p,_]}function Cd(i,e,t,n){const r=Math.hypot(i,e,t,n)||1;return i/=r,e/=r,t/=r,n/=r,[1-2*(e*e+t*t),2*(i*e-t*n),2*(i*t+e*n),2*(i*e+t*n),1-2*(i*i+t*t),2*(e*t-i*n),2*(i*t-e*n),2*(e*t+i*n),1-2*(i*i+e*e)]}function fv(i,e){return[i[0]*e[0]+i[1]*e[1]+i[2]*e[2],i[3]*e[0]+i[4]*e[1]+i[5]*e[2],i[6]*e[0]+i[7]*e[1]+i[8]*e[2]]}class rh{constructor(e){this.doc=e,this.n=e.cables.length,this.anchors=e.cables.map(o=>[o.anchor_m[0],o.anchor_m[1],o.anchor_m[2]]),this.attachments=e.cables.map(o=>[o.attachment_m[0],o.attachment_m[1],o.attachment_m[2]]);const t=this.anchors.map(o=>o[2]),n=e.safety??{};this.floorZ=n.floor_z_m??Math.min(...t),this.ceilingZ=n.ceiling_z_m??Math.max(...t),this.box=n.body_box??{center_m:[0,0,.2],half_extents_m:[.2,.2,.2]};const r=n.rider_point_m??[0,0,.35];this.riderPoint=[r[0],r[1],r[2]],this.gravity=e.gravity_m_s2??9.81;const s=e.limits??{};this.limits={length_min_m:s.length_min_m??null,length_max_m:s.length_max_m??null,cable_speed_max_m_s:s.cable_speed_max_m_s??null,cable_accel_max_m_s2:s.cable_accel_max_m_s2??null,cable_jerk_max_m_s3:s.cable_jerk_max_m_s3??null,tension_min_N:s.tension_min_N??null,tension_max_N:s.tension_max_N??null,tension_rate_max_N_s:s.tension_rate_max_N_s??null},this.homePose=e.home_pose??[0,0,1.5,0,0,0]}doc;n;anchors;attachments;floorZ;ceilingZ;box;riderPoint;gravity;limits;homePose;attachmentsWorld(e,t){return this.attachments.map(n=>{const r=fv(t,n);return[e[0]+r[0],e[1]+r[1],e[2]+r[2]]})}lengths(e){const t=Ug(e[3],e[4],e[5]);return this.attachmentsWorld([e[0],e[1],e[2]],t).map((n,r)=>{const s=this.anchors[r];return Math.hypot(s[0]-n[0],s[1]-n[1],s[2]-n[2])})}footprint(){const e=this.anchors.map(n=>n[0]),t=this.anchors.map(n=>n[1]);return[Math.min(...e),Math.max(...e),Math.min(...t),Math.max(...t)]}}class dv{constructor(e=500,t=1500){this.limit=e,this.coalesceMs=t}limit;coalesceMs;past=[];future=[];lastKey=null;lastAt=0;push(e,t=null,n=Date.now()){t!==null&&t===this.lastKey&&n-this.lastAt<this.coalesceMs||(this.past.push({state:e,key:t,at:n}),this.past.length>this.limit&&this.past.shift()),this.future=[],this.lastKey=t,this.lastAt=n}seal(){this.lastKey=null}undo(e){const t=this.past.pop();return t?(this.future.push(e),this.lastKey=null,t.state):null}redo(e){const t=this.future.pop();return t===void 0?null:(this.past.push({state:e,key:null,at:0}),this.lastKey=null,t)}get canUndo(){return this.past.length>0}get canRedo(){return this.future.length>0}clear(){this.past=[],this.future=[],this.lastKey=null}}const en=i=>i.motion!==void 0,pv=["id","revision","created","updated"];function Hl(i){const e={};for(const[t,n]of Object.entries(i))pv.includes(t)||(e[t]=n);return e}const mv=["format","rig","output_rate_hz"];function Ca(i,e){if(!i||!e||typeof i.$ref!="string")return i;const t=i.$ref.replace(/^#\/\$defs\//,"");return e.$defs?.[t]}function gv(i,e){return JSON.stringify(i)===JSON.stringify(e)}function Pd(i,e){const t=(r,s,o=!1)=>{if(s=Ca(s,e),Array.isArray(r)){const a=s?.items;return r.map(c=>t(c,n(c,a)))}if(r&&typeof r=="object"){const a={};for(const[c,l]of Object.entries(r)){if(l==null)continue;const h=Ca(s?.properties?.[c],e);if(h&&"default"in h&&gv(h.default,l)&&!(o&&mv.includes(c)))continue;const d=t(l,h);d&&typeof d=="object"&&!Array.isArray(d)&&Object.keys(d).length===0&&h&&!(s?.required??[]).includes(c)||(a[c]=d)}return a}return r},n=(r,s)=>{const o=s?.oneOf??s?.anyOf;if(!o)return s;const a=r&&typeof r=="object"&&!Array.isArray(r);for(const c of o){const l=Ca(c,e);if(l&&a&&l.properties&&Object.keys(r).every(h=>h in l.properties)&&(l.required??[]).every(h=>h in r))return l}return Ca(o[0],e)};return t(sh(i),e,!0)}function sh(i){if(Array.isArray(i))return i.map(sh);if(i&&typeof i=="object"){const e={};for(const[t,n]of Object.entries(i))n!=null&&(e[t]=sh(n));return e}return i}function Un(i){const e=t=>{if(Array.isArray(t))return t.map(e);if(t&&typeof t=="object"){const n={};for(const r of Object.keys(t).sort()){const s=t[r];s!==void 0&&(n[r]=e(s))}return n}return t};return JSON.stringify(e(i))}function oi(i){return structuredClone(i)}function Ko(i){const e=String(i??""),t=/^keyframes\[(\d+)\](?:\.([A-Za-z_]+)(?:\[(\d+)\])?)?/.exec(e);return t?{index:Number(t[1]),field:t[2]??null,sub:t[3]!==void 0?Number(t[3]):null,path:e}:{index:null,field:e.split(/[.[]/)[0]||null,sub:null,path:e}}function oh(i,e){const t=i[e];if(en(t))return!0;const n=e===i.length-1,r=n?null:i[e+1],s=!!r&&(en(r)||r.interpolation==="ptp");return e===0||n||(t.hold??0)>0||!!t.stop||s||t.interpolation==="ptp"}function _v(i,e){let t=e-1;for(;t>0&&!oh(i,t);)t--;return Math.max(0,t)}function vv(i){return i.kind==="hold"?"hold":i.kind==="motion"?"motion":i.kind==="ptp"?"ptp":i.timing.startsWith("authored")?"authored":"planned"}function Nc(i,e){const t=Math.hypot(e[0]-i[0],e[1]-i[1],e[2]-i[2]),n=Math.max(Math.abs(e[3]-i[3]),Math.abs(e[4]-i[4]),Math.abs(e[5]-i[5]));return Math.max(.8,t/.4+n/25+.5)}function xv(i,e){const t=i.keyframes,n=[],r=[];let s=0,o=Gl(t,0);if(i.transitions?.from_home&&e){const h=Nc(e,o);r.push({start:0,end:h,cls:"ptp",keyframes:[0],segment:null}),s=h}let a=0,c=s;for(let h=0;h<t.length;h++){const d=t[h];if(en(d)){n.push({index:h,time:s,end:s+d.duration,estimated:!1,timed:!1}),r.push({start:s,end:s+d.duration,cls:"motion",keyframes:[h],segment:null}),s+=d.duration,a=h,c=s;continue}const f=d.t!==void 0&&d.t!==null;if(h>0){const p=s;if(s=f?d.t:s+Nc(o,d.pose),o=d.pose,d.interpolation==="ptp")r.push({start:p,end:s,cls:"ptp",keyframes:[h-1,h],segment:null});else if(oh(t,h)){const _=yv(a,h),b=_.slice(1).every(g=>{const v=t[g];return!en(v)&&v.t!==void 0&&v.t!==null});r.push({start:c,end:s,cls:b?"authored":"planned",keyframes:_,segment:null})}}n.push({index:h,time:s,end:s+(d.hold??0),estimated:!f&&h>0,timed:f}),(d.hold??0)>0&&(r.push({start:s,end:s+d.hold,cls:"hold",keyframes:[h],segment:null}),s+=d.hold),oh(t,h)&&(a=h,c=s)}if(i.transitions?.to_home&&e){const h=Nc(o,e);r.push({start:s,end:s+h,cls:"ptp",keyframes:[t.length-1],segment:null}),s+=h}let l=1/0;for(let h=n.length-1;h>=0;h--){const d=n[h];if(d.timed){l=Math.min(l,d.time);continue}if(d.estimated&&d.end>l){const f=d.end-d.time;d.end=Math.max(0,l-.05),d.time=Math.max(0,d.end-f)}l=Math.min(l,d.time)}return{items:n,segments:r.map(h=>({...h,end:Math.max(h.start,h.end)})),duration:Math.max(s,1)}}function yv(i,e){const t=[];for(let n=i;n<=e;n++)t.push(n);return t}function Ld(i,e,t){const n=i.keyframes.length,r=new Array(n).fill(null),s=new Array(n).fill(null),o=(h,d)=>{h>=0&&h<n&&(r[h]===null||d<r[h])&&(r[h]=d)},a=[];let c=0;e.forEach((h,d)=>{const f=h.start_s+h.duration_s;c=Math.max(c,f);const p=vv(h);a.push({start:h.start_s,end:f,cls:p,keyframes:h.keyframes,segment:h.segment});const _=h.keyframes;if(h.kind==="hold"){o(_[0],h.start_s),s[_[0]]=f;return}if(h.kind==="motion"){o(_[0],h.start_s),s[_[0]]=f;return}if(_.length===1){d===0?o(_[0],f):o(_[0],h.start_s);return}o(_[0],h.start_s),o(_[_.length-1],f);const b=_.slice(1,-1);if(b.length){const g=Sv(i,_,h.start_s,f);b.forEach((v,S)=>{const M=t?.(v,h.start_s,f);o(v,M??g[S+1])})}});const l=[];for(let h=0;h<n;h++){const d=i.keyframes[h],f=r[h]??0,p=!en(d)&&d.t!==void 0&&d.t!==null;l.push({index:h,time:f,end:s[h]??f,estimated:!1,timed:p})}return{items:l,segments:a,duration:Math.max(c,.001)}}function Sv(i,e,t,n){const r=e.map(a=>i.keyframes[a].pose??[0,0,0,0,0,0]),s=[0];for(let a=1;a<r.length;a++){const c=r[a-1],l=r[a];s.push(s[a-1]+Math.hypot(l[0]-c[0],l[1]-c[1],l[2]-c[2])+.5*(Math.PI/180)*Math.hypot(l[3]-c[3],l[4]-c[4],l[5]-c[5]))}const o=s[s.length-1]||1;return s.map(a=>t+(n-t)*a/o)}const Pa=(i,e)=>Math.ceil(i/e-1e-9)*e,eo=i=>Math.round(i*1e6)/1e6;function La(i,e,t){for(let n=e+1;n<i.keyframes.length;n++){const r=i.keyframes[n];!en(r)&&r.t!==void 0&&r.t!==null&&(r.t=eo(r.t+t))}}function Mv(i,e){if(!e||e.keyframe===void 0||e.keyframe===null)return[];const t=[],n=e.keyframe,r=i.keyframes[n];if(!r)return t;const s=e.min_feasible_duration_s??null,o=e.requested_duration_s??null;if(e.kind==="authored timing infeasible"&&s&&o&&s>o){const a=Pa(s*1.005/o,.001);if(en(r))t.push({label:`Use the minimum (${(o*a).toFixed(2)} s)`,title:`play the motion ${a.toFixed(3)}× slower: duration and ramp ×${a.toFixed(3)}, frequencies ÷${a.toFixed(3)}`,apply:c=>{const l=oi(c),h=l.keyframes[n];return h.duration=eo(h.duration*a),h.ramp=eo((h.ramp??1)*a),h.omega_rad_s=h.omega_rad_s.map(d=>eo(d/a)),La(l,n,h.duration-c.keyframes[n].duration),l}});else if(r.t!==void 0&&r.t!==null){const c=Pa(Math.max(0,s-o),.01);t.push({label:`Use the minimum (≈${s.toFixed(2)} s)`,title:`plan segment ${e.segment} (jerk-limited, time-optimal: about ${s.toFixed(3)} s instead of the authored ${o.toFixed(3)} s): its keyframes lose their t; later times shift by ${c.toFixed(2)} s`,apply:l=>{const h=oi(l),d=_v(h.keyframes,n);for(let f=d+1;f<=n;f++){const p=h.keyframes[f];en(p)||delete p.t}return La(h,n,c),h}})}i.planning?.stretch_infeasible||t.push({label:"Stretch",title:"planning.stretch_infeasible: true — play segments that break a limit uniformly slower (by the smallest factor that meets every limit)",apply:c=>{const l=oi(c);return l.planning={...l.planning??{},stretch_infeasible:!0},l}})}else if(e.kind==="ptp infeasible"&&s&&!en(r)&&r.t!==void 0&&r.t!==null&&o){const a=Pa(s*1.005,.01)-o;t.push({label:`Use the minimum (${(o+a).toFixed(2)} s)`,title:`the PTP move into keyframes[${n}] lasts at least ${s.toFixed(3)} s: t ${r.t} → ${eo(r.t+a)} s; later times shift by the difference`,apply:c=>{const l=oi(c);return l.keyframes[n].t=eo(r.t+a),La(l,n,a),l}})}else if(e.kind==="requested time too short"&&!en(r)&&r.t!==void 0&&r.t!==null&&e.limit){const a=Pa(e.limit,.01);t.push({label:`Use the earliest time (${a.toFixed(2)} s)`,title:`the platform arrives at ${e.limit.toFixed(3)} s at the earliest: t ${r.t} → ${a} s; later times shift by the difference`,apply:c=>{const l=oi(c);return l.keyframes[n].t=a,La(l,n,a-r.t),l}})}return t}const bv={format:"vss-ride/1",name:"untitled",rig:"williams2007",output_rate_hz:1e3,keyframes:[{pose:[0,0,1.5,0,0,0]},{pose:[.2,0,1.6,0,5,0],hold:1}]},Dd=[{name:"Heave (z sine)",motion:{motion:"sine",duration:8,amplitude:[0,0,.2,0,0,0],omega_rad_s:[0,0,2,0,0,0],ramp:1}},{name:"Roll (γ sine)",motion:{motion:"sine",duration:8,amplitude:[0,0,0,0,0,8],omega_rad_s:[0,0,0,0,0,2],ramp:1}},{name:"Pitch (β sine)",motion:{motion:"sine",duration:8,amplitude:[0,0,0,0,8,0],omega_rad_s:[0,0,0,0,2,0],ramp:1}},{name:"Yaw (α sine)",motion:{motion:"sine",duration:8,amplitude:[0,0,0,10,0,0],omega_rad_s:[0,0,0,1.5,0,0],ramp:1}},{name:"Surge (x sine)",motion:{motion:"sine",duration:8,amplitude:[.15,0,0,0,0,0],omega_rad_s:[1.5,0,0,0,0,0],ramp:1}},{name:"Paper §5.3 (z + α)",motion:{motion:"sine",duration:10,amplitude:[0,0,1,30,0,0],omega_rad_s:[0,0,1,2,0,0],ramp:1}}];function Gl(i,e){for(let t=Math.min(e,i.length-1);t>=0;t--){const n=i[t];if(!en(n))return n.pose}return[0,0,1.5,0,0,0]}const Ev=i=>i===null?"null":Array.isArray(i)?"array":typeof i=="number"?Number.isInteger(i)?"integer":"number":typeof i;function wv(i,e){const t=Ev(i);return e==="number"?t==="number"||t==="integer":t===e}const No=(i,e)=>typeof e=="number"?`${i}[${e}]`:i?`${i}.${e}`:e;class Tv{constructor(e){this.root=e}root;resolve(e){let t=0;for(;e.$ref&&t++<20;){const n=e.$ref.replace(/^#\/\$defs\//,""),r=this.root.$defs?.[n];if(!r)break;e={...r,...Object.fromEntries(Object.entries(e).filter(([s])=>s!=="$ref"))}}return e}schemaAt(e,t){let n=this.root,r=t;for(const s of e){if(!n||(n=this.resolve(n),(n.oneOf||n.anyOf)&&(n=this.pick(n.oneOf??n.anyOf,r)),!n))return;n=this.resolve(n),typeof s=="number"?n=n.items:n=n.properties?.[s],r=r&&typeof r=="object"?r[s]:void 0}return n&&(n=this.resolve(n)),n}pick(e,t){let n,r=1/0;for(const s of e){const o=this.errors(t,s,"").length;if(o===0)return s;const a=this.resolve(s),c=a.properties&&Object.entries(a.properties).find(([,h])=>"const"in this.resolve(h)),l=c&&t&&typeof t=="object"&&t[c[0]]===this.resolve(c[1]).const?-1e3:0;o+l<r&&(n=s,r=o+l)}return n}validate(e){return this.errors(e,this.root,"")}errors(e,t,n){const r=this.resolve(t),s=[],o=(a,c=n)=>s.push({loc:c,msg:a});if(r.anyOf||r.oneOf){const a=r.anyOf??r.oneOf,c=a.filter(l=>this.errors(e,l,n).length===0).length;if(c===0)return this.errors(e,this.pick(a,e)??a[0],n);r.oneOf&&c>1&&o("matches more than one variant")}if(r.const!==void 0&&e!==r.const&&o(`must be ${JSON.stringify(r.const)}`),r.enum&&!r.enum.some(a=>a===e)&&o(`must be one of ${r.enum.map(a=>JSON.stringify(a)).join(", ")}`),r.type){const a=Array.isArray(r.type)?r.type:[r.type];if(!a.some(c=>wv(e,c)))return o(`must be ${a.map(c=>c==="array"?"a list":c==="object"?"an object":c==="integer"?"an integer":`a ${c}`).join(" or ")}`),s}if(typeof e=="number"&&(Number.isFinite(e)||o("must be a finite number"),r.minimum!==void 0&&e<r.minimum&&o(`must be ≥ ${r.minimum}`),r.maximum!==void 0&&e>r.maximum&&o(`must be ≤ ${r.maximum}`),r.exclusiveMinimum!==void 0&&e<=r.exclusiveMinimum&&o(`must be > ${r.exclusiveMinimum}`),r.exclusiveMaximum!==void 0&&e>=r.exclusiveMaximum&&o(`must be < ${r.exclusiveMaximum}`)),typeof e=="string"&&(r.minLength!==void 0&&e.length<r.minLength&&o(r.minLength===1?"must not be empty":`at least ${r.minLength} characters`),r.maxLength!==void 0&&e.length>r.maxLength&&o(`at most ${r.maxLength} characters`)),Array.isArray(e)&&(r.minItems!==void 0&&e.length<r.minItems&&o(`needs at least ${r.minItems} items, has ${e.length}`),r.maxItems!==void 0&&e.length>r.maxItems&&o(`takes at most ${r.maxItems} items, has ${e.length}`),r.items&&e.forEach((a,c)=>s.push(...this.errors(a,r.items,No(n,c))))),e&&typeof e=="object"&&!Array.isArray(e)){const a=e;for(const c of r.required??[])(!(c in a)||a[c]===void 0)&&o("is required",No(n,c));for(const[c,l]of Object.entries(a)){if(l===void 0)continue;const h=r.properties?.[c];h?s.push(...this.errors(l,h,No(n,c))):r.additionalProperties===!1?o("is not a known field",No(n,c)):r.additionalProperties&&typeof r.additionalProperties=="object"&&s.push(...this.errors(l,r.additionalProperties,No(n,c)))}}return s}}class ac{ls=new Set;version=0;subscribe(e){return this.ls.add(e),()=>this.ls.delete(e)}emit(){this.version++;for(const e of[...this.ls])e()}}const Fs={key:i=>`vss.draft.${i}`,get(i){try{const e=localStorage.getItem(this.key(i));return e?JSON.parse(e):null}catch{return null}},put(i,e){try{localStorage.setItem(this.key(i),JSON.stringify(e))}catch{}},drop(i){try{localStorage.removeItem(this.key(i))}catch{}}},Da={phase:"idle",job:null,progress:0,stage:"",message:"",report:null,fixes:[],summary:null,doc:null,startedAt:0};class Av extends ac{constructor(e,t,n){super(),this.api=e,this.id=t,this.schema=n,this.validator=n?new Tv(n):null,this.doc={name:"",keyframes:[]},this.saved=this.doc}api;id;schema;doc;saved;etag="";revision=0;history=new dv;selected=null;serverErrors=[];banner=null;conflict=null;draft=null;saving=!1;compileState={...Da};track=null;trackLoading=null;rig=null;rigError="";validator;draftTimer=null;worker=null;abort=null;clientErrorsCache={v:-1,errs:[]};async load(){const e=await this.api.getRide(this.id);this.adopt(e.data,e.etag??"");const t=Fs.get(this.id);this.draft=t&&Un(t.doc)!==Un(this.saved)?t:null,this.emit(),await this.loadRig(),await this.loadLastTrack()}adopt(e,t){this.etag=t,this.revision=Number(e.revision??0),this.saved=Pd(Hl(e),this.schema??void 0),this.doc=oi(this.saved),this.conflict=null}async loadRig(){const e=this.doc.rig??"williams2007";if(!(this.rig&&(this.rig.doc.name===e||this.rig.doc.id===e))){try{let t;try{t=await this.api.getRig(e)}catch(n){if(!(n instanceof Ri)||n.status!==404)throw n;const s=(await this.api.listRigs()).data.find(o=>o.name===e||o.id===e);if(!s)throw n;t=await this.api.getRig(s.id)}this.rig=new rh(t.data),this.rigError=""}catch(t){this.rigError=`rig ${e}: ${t.message}`}this.emit()}}async loadLastTrack(){try{const t=[...(await this.api.jobs(`ride_id=${encodeURIComponent(this.id)}&kind=compile&limit=500`)).data].reverse().find(n=>n.state==="succeeded"&&n.revision===this.revision&&n.track_url);t&&!this.track&&this.compileState.phase==="idle"&&(this.compileState={...Da,phase:"verified",job:t,progress:1,stage:"done",summary:t.report,doc:oi(this.saved),startedAt:performance.now()},this.emit(),this.loadTrack(t))}catch{}}get dirty(){return Un(this.doc)!==Un(this.saved)}get clientErrors(){return this.clientErrorsCache.v!==this.version&&(this.clientErrorsCache={v:this.version,errs:this.validator?this.validator.validate(this.doc):[]}),this.clientErrorsCache.errs}errorsAt(e){return[...this.clientErrors,...this.serverErrors].filter(n=>Ko(n.loc).index===e)}edit(e,t=null){const n=this.doc,r=oi(n),s=e(r)??r;Un(s)!==Un(n)&&(this.history.push(n,t),this.doc=s,this.afterEdit(n))}replaceDoc(e,t=null){this.edit(()=>oi(e),t)}afterEdit(e){const t=e?.keyframes,n=this.doc.keyframes;this.serverErrors=!t||t.length!==n.length?[]:this.serverErrors.filter(r=>{const s=Ko(r.loc).index;return s!==null&&Un(t[s])===Un(n[s])}),this.selected!==null&&this.selected>=this.doc.keyframes.length&&(this.selected=this.doc.keyframes.length?this.doc.keyframes.length-1:null),this.scheduleDraft(),(this.doc.rig??"williams2007")!==(this.rig?.doc.name??"")&&this.loadRig(),this.emit()}undo(){const e=this.history.undo(this.doc);if(e){const t=this.doc;this.doc=e,this.afterEdit(t)}}redo(){const e=this.history.redo(this.doc);if(e){const t=this.doc;this.doc=e,this.afterEdit(t)}}select(e){e!==null&&(e<0||e>=this.doc.keyframes.length)||this.selected!==e&&(this.selected=e,this.history.seal(),this.emit())}scheduleDraft(){this.draftTimer&&clearTimeout(this.draftTimer),this.draftTimer=setTimeout(()=>{this.dirty?Fs.put(this.id,{doc:this.doc,baseRevision:this.revision,savedAt:Date.now()}):Fs.drop(this.id)},300)}restoreDraft(){if(!this.draft)return;const e=this.draft;this.draft=null,this.replaceDoc(e.doc)}discardDraft(){Fs.drop(this.id),this.draft=null,this.emit()}async save(){if(this.saving)return!1;const e=this.clientErrors;if(e.length)return this.banner={kind:"error",text:`Fix ${e.length} error${e.length>1?"s":""} before saving: ${e[0].loc}: ${e[0].msg}`},this.emit(),!1;if(!this.dirty)return!0;this.saving=!0,this.banner=null,this.emit();try{const t=await this.api.updateRide(this.id,this.doc,this.etag),n=this.doc;return this.etag=t.etag??this.etag,this.revision=Number(t.data.revision??this.revision+1),this.saved=Pd(Hl(t.data),this.schema??void 0),Un(n)===Un(this.doc)&&(this.doc=oi(this.saved)),this.serverErrors=[],this.conflict=null,Fs.drop(this.id),this.draft=null,!0}catch(t){return this.handleError(t,"Save failed"),!1}finally{this.saving=!1,this.emit()}}handleError(e,t){if(e instanceof Ri)if(e.status===412||e.status===428){const n=e.problem.current_revision;this.conflict={message:e.status===412?`This ride was changed elsewhere${typeof n=="number"?` (now at revision ${n}; you edited revision ${this.revision})`:""}. ${e.detail}`:`${e.title}: ${e.detail}`,currentRevision:typeof n=="number"?n:null}}else{this.serverErrors=e.errors,this.banner={kind:"error",text:`${t}: ${e.detail}`};const n=e.errors.map(r=>Ko(r.loc).index).find(r=>r!==null);n!=null&&(this.selected=n)}else this.banner={kind:"error",text:`${t}: ${e.message}`}}async reload(){const e=await this.api.getRide(this.id);this.adopt(e.data,e.etag??""),this.history.clear(),Fs.drop(this.id),this.draft=null,this.serverErrors=[],this.banner={kind:"info",text:`Reloaded revision ${this.revision}.`},this.emit()}async compile(){if(["saving","queued","running"].includes(this.compileState.phase))return;this.abort?.abort();const e=this.abort=new AbortController;if(this.compileState={...Da,phase:"saving",stage:"saving",startedAt:performance.now()},this.emit(),(this.dirty||this.clientErrors.length)&&!await this.save()){this.compileState={...Da,phase:"error",message:this.banner?.text??this.conflict?.message??"save failed"},this.emit();return}const t=oi(this.saved);try{const r=(await this.api.compile(this.id)).data;this.compileState={...this.compileState,phase:"queued",job:r,stage:r.stage,progress:r.progress,doc:t},this.emit();const s=await this.api.waitJob(r.id,o=>{this.compileState={...this.compileState,job:o,phase:o.state==="running"?"running":this.compileState.phase,progress:o.progress,stage:o.stage},this.emit()},e.signal);if(s.state==="succeeded")this.compileState={...this.compileState,phase:"verified",job:s,progress:1,stage:"done",summary:s.report,verifiedAt:performance.now()},this.serverErrors=[],this.emit(),this.loadTrack(s);else if(s.state==="failed"){const o=s.error??{},a=o.report??null,l=[...Array.isArray(o.errors)?o.errors:[]];if(a&&typeof a.keyframe=="number"){const d=/wrench-feasible|tension margin/.test(String(a.kind??a.constraint??""))?"pose":Rv(t,a.keyframe);l.push({loc:`keyframes[${a.keyframe}]${d?"."+d:""}`,msg:o.message??"infeasible"})}this.serverErrors=l;const h=l.map(d=>Ko(d.loc).index).find(d=>d!==null);h!=null&&(this.selected=h),this.compileState={...this.compileState,phase:"failed",job:s,message:o.message??"the compile failed",report:a,fixes:Mv(this.doc,a)},this.emit()}else this.compileState={...this.compileState,phase:"cancelled",job:s,message:"cancelled"},this.emit()}catch(n){if(n.name==="AbortError")return;this.handleError(n,"Compile failed"),this.compileState={...this.compileState,phase:"error",message:n instanceof Ri?`${n.title}: ${n.detail}`:n.message},this.emit()}}async cancelCompile(){const e=this.compileState.job;if(e)try{await this.api.cancelJob(e.id)}catch{}}applyFix(e){this.replaceDoc(e.apply(this.doc)),this.compileState={...this.compileState,fixes:[]},this.banner={kind:"info",text:`Applied: ${e.title}. Compile again to check.`},this.emit()}loadTrack(e){if(!e.track_url)return;this.worker?.terminate();const t=this.worker=new Worker(new URL("/assets/trackWorker-Kxoi9DwF.js",import.meta.url),{type:"module"}),n=performance.now();this.trackLoading={stage:"download",fraction:0},this.emit(),t.onmessage=r=>{const s=r.data;if(s.type==="progress"){this.trackLoading={stage:s.stage,fraction:s.fraction},this.emit();return}if(t.terminate(),this.worker===t&&(this.worker=null),this.trackLoading=null,s.type==="error"){this.banner={kind:"error",text:`Track: ${s.message}`},this.emit();return}this.track&&(URL.revokeObjectURL(this.track.url),URL.revokeObjectURL(this.track.reportUrl));const o=JSON.parse(s.track.meta.rig??"{}"),a=`${e.report?.ride??this.doc.name??"track"}-r${e.revision??""}`,c=s.track.attachments["verification.json"]??JSON.stringify(e.report??{},null,1);this.track={track:s.track,riderG:s.riderG,msdvT:s.msdvT,msdv:s.msdv,sha256:s.sha256,etag:s.etag,url:URL.createObjectURL(s.blob),reportUrl:URL.createObjectURL(new Blob([c],{type:"application/json"})),fileName:a.replace(/[^\w.-]+/g,"_"),bytes:s.bytes,rig:new rh(o),limits:JSON.parse(s.track.meta.limits??"{}"),jobId:e.id,revision:e.revision,timings:{...s.timings,ready_ms:performance.now()-n}},this.emit()},t.onerror=r=>{this.trackLoading=null,this.banner={kind:"error",text:`Track worker: ${r.message}`},this.emit()},t.postMessage({url:e.track_url,key:this.api.key})}get plannedSegments(){const e=this.compileState;return e.phase!=="verified"||!e.summary||!e.doc||Un(e.doc.keyframes)!==Un(this.doc.keyframes)||Un(e.doc.transitions??{})!==Un(this.doc.transitions??{})?null:e.summary.segments??null}dispose(){this.abort?.abort(),this.worker?.terminate(),this.track&&(URL.revokeObjectURL(this.track.url),URL.revokeObjectURL(this.track.reportUrl))}}function Rv(i,e){const t=i.keyframes[e];return t?en(t)?"duration":t.t!==void 0&&t.t!==null?"t":"":""}class Cv extends ac{time=0;duration=0;playing=!1;speed=1;raf=0;last=0;tickers=new Set;frames=0;onTick(e){return this.tickers.add(e),()=>this.tickers.delete(e)}lastFrameMs=0;tick=e=>{this.lastFrameMs=e-this.last;const t=Math.min(.1,(e-this.last)/1e3);this.last=e;let n=this.time+t*this.speed;n>=this.duration&&(n=this.duration,this.playing=!1),this.time=n,this.frames++;for(const r of this.tickers)r(n);this.playing?this.raf=requestAnimationFrame(this.tick):this.emit()};play(){this.playing||this.duration<=0||(this.time>=this.duration-1e-9&&(this.time=0),this.playing=!0,this.last=performance.now(),this.lastFrameMs=0,this.raf=requestAnimationFrame(this.tick),this.emit())}pause(){this.playing&&(this.playing=!1,cancelAnimationFrame(this.raf),this.emit())}toggle(){this.playing?this.pause():this.play()}seek(e){this.time=Math.max(0,Math.min(this.duration,e));for(const t of this.tickers)t(this.time);this.emit()}setDuration(e){this.duration=e,this.time>e&&(this.time=e),this.emit()}}const ah=(i,e,t)=>`${i}|${e.map(n=>n.toFixed(5)).join(",")}|${t}`;class Fg extends ac{constructor(e){super(),this.api=e}api;result=null;error="";pending=!1;want=null;busy=!1;cache=new Map;request(e,t,n){if(!t){this.want=null,this.result=null,this.emit();return}const r=this.cache.get(ah(e,t,n));if(r){this.want=null,this.result=r,this.pending=!1,this.emit();return}this.want={rig:e,pose:[...t],margin:n},this.pending=!0,this.emit(),this.pump()}async pump(){if(!this.busy){this.busy=!0;try{for(;this.want;){const e=this.want;this.want=null;const t=performance.now();try{const n={rig:e.rig,pose:e.pose},[r,s,o]=await Promise.all([this.api.analysis("ik",n),this.api.analysis("tensions",{...n,method:"qp"}),this.api.analysis("feasibility",{...n,margin_N:e.margin})]),a={pose:e.pose,lengths:r.data.lengths_m,tensions:s.data.tensions_N,margin:o.data.tension_margin_N,required:e.margin,feasible:o.data.feasible&&o.data.tension_margin_N>=e.margin&&o.data.lengths_in_range!==!1,lengthsInRange:o.data.lengths_in_range!==!1,ms:performance.now()-t};this.cache.set(ah(e.rig,e.pose,e.margin),a),this.cache.size>2e3&&this.cache.clear(),this.want||(this.result=a,this.error="")}catch(n){this.error=n.message}}}finally{this.busy=!1,this.pending=!1,this.emit()}}}}class Pv extends ac{constructor(e,t=3){super(),this.api=e,this.concurrency=t}api;concurrency;map=new Map;queue=[];active=0;get(e,t,n){const r=ah(e,t,n),s=this.map.get(r);return s===void 0&&t.every(Number.isFinite)&&(this.map.set(r,"pending"),this.queue.push({key:r,rig:e,pose:[...t],margin:n}),queueMicrotask(()=>this.pump())),s??"pending"}pump(){for(;this.active<this.concurrency&&this.queue.length;){const e=this.queue.shift();this.active++,this.api.analysis("feasibility",{rig:e.rig,pose:e.pose,margin_N:e.margin}).then(t=>this.map.set(e.key,{feasible:t.data.feasible&&t.data.tension_margin_N>=e.margin&&t.data.lengths_in_range!==!1,margin:t.data.tension_margin_N})).catch(()=>this.map.set(e.key,{feasible:!1,margin:NaN})).finally(()=>{this.active--,this.emit(),this.pump()})}}}function Lv(i){return i&&i.__esModule&&Object.prototype.hasOwnProperty.call(i,"default")?i.default:i}var Vn={},Ia={},Ur={},Id;function xa(){if(Id)return Ur;Id=1;function i(o){return typeof o>"u"||o===null}function e(o){return typeof o=="object"&&o!==null}function t(o){return Array.isArray(o)?o:i(o)?[]:[o]}function n(o,a){if(a){const c=Object.keys(a);for(let l=0,h=c.length;l<h;l+=1){const d=c[l];o[d]=a[d]}}return o}function r(o,a){let c="";for(let l=0;l<a;l+=1)c+=o;return c}function s(o){return o===0&&Number.NEGATIVE_INFINITY===1/o}return Ur.isNothing=i,Ur.isObject=e,Ur.toArray=t,Ur.repeat=r,Ur.isNegativeZero=s,Ur.extend=n,Ur}var Uc,Nd;function ya(){if(Nd)return Uc;Nd=1;function i(t,n){let r="";const s=t.reason||"(unknown reason)";return t.mark?(t.mark.name&&(r+='in "'+t.mark.name+'" '),r+="("+(t.mark.line+1)+":"+(t.mark.column+1)+")",!n&&t.mark.snippet&&(r+=`

`+t.mark.snippet),s+" "+r):s}function e(t,n){Error.call(this),this.name="YAMLException",this.reason=t,this.mark=n,this.message=i(this,!1),Error.captureStackTrace?Error.captureStackTrace(this,this.constructor):this.stack=new Error().stack||""}return e.prototype=Object.create(Error.prototype),e.prototype.constructor=e,e.prototype.toString=function(n){return this.name+": "+i(this,n)},Uc=e,Uc}var Fc,Ud;function Dv(){if(Ud)return Fc;Ud=1;const i=xa();function e(r,s,o,a,c){let l="",h="";const d=Math.floor(c/2)-1;return a-s>d&&(l=" ... ",s=a-d+l.length),o-a>d&&(h=" ...",o=a+d-h.length),{str:l+r.slice(s,o).replace(/\t/g,"→")+h,pos:a-s+l.length}}function t(r,s){return i.repeat(" ",s-r.length)+r}function n(r,s){if(s=Object.create(s||null),!r.buffer)return null;s.maxLength||(s.maxLength=79),typeof s.indent!="number"&&(s.indent=1),typeof s.linesBefore!="number"&&(s.linesBefore=3),typeof s.linesAfter!="number"&&(s.linesAfter=2);const o=/\r?\n|\r|\0/g,a=[0],c=[];let l,h=-1;for(;l=o.exec(r.buffer);)c.push(l.index),a.push(l.index+l[0].length),r.position<=l.index&&h<0&&(h=a.length-2);h<0&&(h=a.length-1);let d="";const f=Math.min(r.line+s.linesAfter,c.length).toString().length,p=s.maxLength-(s.indent+f+3);for(let b=1;b<=s.linesBefore&&!(h-b<0);b++){const g=e(r.buffer,a[h-b],c[h-b],r.position-(a[h]-a[h-b]),p);d=i.repeat(" ",s.indent)+t((r.line-b+1).toString(),f)+" | "+g.str+`
`+d}const _=e(r.buffer,a[h],c[h],r.position,p);d+=i.repeat(" ",s.indent)+t((r.line+1).toString(),f)+" | "+_.str+`
`,d+=i.repeat("-",s.indent+f+3+_.pos)+`^
`;for(let b=1;b<=s.linesAfter&&!(h+b>=c.length);b++){const g=e(r.buffer,a[h+b],c[h+b],r.position-(a[h]-a[h+b]),p);d+=i.repeat(" ",s.indent)+t((r.line+b+1).toString(),f)+" | "+g.str+`
`}return d.replace(/\n$/,"")}return Fc=n,Fc}var Oc,Fd;function ii(){if(Fd)return Oc;Fd=1;const i=ya(),e=["kind","multi","resolve","construct","instanceOf","predicate","represent","representName","defaultStyle","styleAliases"],t=["scalar","sequence","mapping"];function n(s){const o={};return s!==null&&Object.keys(s).forEach(function(a){s[a].forEach(function(c){o[String(c)]=a})}),o}function r(s,o){if(o=o||{},Object.keys(o).forEach(function(a){if(e.indexOf(a)===-1)throw new i('Unknown option "'+a+'" is met in definition of "'+s+'" YAML type.')}),this.options=o,this.tag=s,this.kind=o.kind||null,this.resolve=o.resolve||function(){return!0},this.construct=o.construct||function(a){return a},this.instanceOf=o.instanceOf||null,this.predicate=o.predicate||null,this.represent=o.represent||null,this.representName=o.representName||null,this.defaultStyle=o.defaultStyle||null,this.multi=o.multi||!1,this.styleAliases=n(o.styleAliases||null),t.indexOf(this.kind)===-1)throw new i('Unknown kind "'+this.kind+'" is specified for "'+s+'" YAML type.')}return Oc=r,Oc}var kc,Od;function Og(){if(Od)return kc;Od=1;const i=ya(),e=ii();function t(s,o){const a=[];return s[o].forEach(function(c){let l=a.length;a.forEach(function(h,d){h.tag===c.tag&&h.kind===c.kind&&h.multi===c.multi&&(l=d)}),a[l]=c}),a}function n(){const s={scalar:{},sequence:{},mapping:{},fallback:{},multi:{scalar:[],sequence:[],mapping:[],fallback:[]}};function o(a){a.multi?(s.multi[a.kind].push(a),s.multi.fallback.push(a)):s[a.kind][a.tag]=s.fallback[a.tag]=a}for(let a=0,c=arguments.length;a<c;a+=1)arguments[a].forEach(o);return s}function r(s){return this.extend(s)}return r.prototype.extend=function(o){let a=[],c=[];if(o instanceof e)c.push(o);else if(Array.isArray(o))c=c.concat(o);else if(o&&(Array.isArray(o.implicit)||Array.isArray(o.explicit)))o.implicit&&(a=a.concat(o.implicit)),o.explicit&&(c=c.concat(o.explicit));else throw new i("Schema.extend argument should be a Type, [ Type ], or a schema definition ({ implicit: [...], explicit: [...] })");a.forEach(function(h){if(!(h instanceof e))throw new i("Specified list of YAML types (or a single Type object) contains a non-Type object.");if(h.loadKind&&h.loadKind!=="scalar")throw new i("There is a non-scalar type in the implicit list of a schema. Implicit resolving of such types is not supported.");if(h.multi)throw new i("There is a multi type in the implicit list of a schema. Multi tags can only be listed as explicit.")}),c.forEach(function(h){if(!(h instanceof e))throw new i("Specified list of YAML types (or a single Type object) contains a non-Type object.")});const l=Object.create(r.prototype);return l.implicit=(this.implicit||[]).concat(a),l.explicit=(this.explicit||[]).concat(c),l.compiledImplicit=t(l,"implicit"),l.compiledExplicit=t(l,"explicit"),l.compiledTypeMap=n(l.compiledImplicit,l.compiledExplicit),l},kc=r,kc}var Bc,kd;function kg(){if(kd)return Bc;kd=1;const i=ii();return Bc=new i("tag:yaml.org,2002:str",{kind:"scalar",construct:function(e){return e!==null?e:""}}),Bc}var zc,Bd;function Bg(){if(Bd)return zc;Bd=1;const i=ii();return zc=new i("tag:yaml.org,2002:seq",{kind:"sequence",construct:function(e){return e!==null?e:[]}}),zc}var Hc,zd;function zg(){if(zd)return Hc;zd=1;const i=ii();return Hc=new i("tag:yaml.org,2002:map",{kind:"mapping",construct:function(e){return e!==null?e:{}}}),Hc}var Gc,Hd;function Hg(){if(Hd)return Gc;Hd=1;const i=Og();return Gc=new i({explicit:[kg(),Bg(),zg()]}),Gc}var Vc,Gd;function Gg(){if(Gd)return Vc;Gd=1;const i=ii();function e(r){if(r===null)return!0;const s=r.length;return s===1&&r==="~"||s===4&&(r==="null"||r==="Null"||r==="NULL")}function t(){return null}function n(r){return r===null}return Vc=new i("tag:yaml.org,2002:null",{kind:"scalar",resolve:e,construct:t,predicate:n,represent:{canonical:function(){return"~"},lowercase:function(){return"null"},uppercase:function(){return"NULL"},camelcase:function(){return"Null"},empty:function(){return""}},defaultStyle:"lowercase"}),Vc}var Wc,Vd;function Vg(){if(Vd)return Wc;Vd=1;const i=ii();function e(r){if(r===null)return!1;const s=r.length;return s===4&&(r==="true"||r==="True"||r==="TRUE")||s===5&&(r==="false"||r==="False"||r==="FALSE")}function t(r){return r==="true"||r==="True"||r==="TRUE"}function n(r){return Object.prototype.toString.call(r)==="[object Boolean]"}return Wc=new i("tag:yaml.org,2002:bool",{kind:"scalar",resolve:e,construct:t,predicate:n,represent:{lowercase:function(r){return r?"true":"false"},uppercase:function(r){return r?"TRUE":"FALSE"},camelcase:function(r){return r?"True":"False"}},defaultStyle:"lowercase"}),Wc}var Xc,Wd;function Wg(){if(Wd)return Xc;Wd=1;const i=xa(),e=ii();function t(l){return l>=48&&l<=57||l>=65&&l<=70||l>=97&&l<=102}function n(l){return l>=48&&l<=55}function r(l){return l>=48&&l<=57}function s(l){if(l===null)return!1;const h=l.length;let d=0,f=!1;if(!h)return!1;let p=l[d];if((p==="-"||p==="+")&&(p=l[++d]),p==="0"){if(d+1===h)return!0;if(p=l[++d],p==="b"){for(d++;d<h;d++){if(p=l[d],p!=="0"&&p!=="1")return!1;f=!0}return f&&isFinite(o(l))}if(p==="x"){for(d++;d<h;d++){if(!t(l.charCodeAt(d)))return!1;f=!0}return f&&isFinite(o(l))}if(p==="o"){for(d++;d<h;d++){if(!n(l.charCodeAt(d)))return!1;f=!0}return f&&isFinite(o(l))}}for(;d<h;d++){if(!r(l.charCodeAt(d)))return!1;f=!0}return f?isFinite(o(l)):!1}function o(l){let h=l,d=1,f=h[0];if((f==="-"||f==="+")&&(f==="-"&&(d=-1),h=h.slice(1),f=h[0]),h==="0")return 0;if(f==="0"){if(h[1]==="b")return d*parseInt(h.slice(2),2);if(h[1]==="x")return d*parseInt(h.slice(2),16);if(h[1]==="o")return d*parseInt(h.slice(2),8)}return d*parseInt(h,10)}function a(l){return o(l)}function c(l){return Object.prototype.toString.call(l)==="[object Number]"&&l%1===0&&!i.isNegativeZero(l)}return Xc=new e("tag:yaml.org,2002:int",{kind:"scalar",resolve:s,construct:a,predicate:c,represent:{binary:function(l){return l>=0?"0b"+l.toString(2):"-0b"+l.toString(2).slice(1)},octal:function(l){return l>=0?"0o"+l.toString(8):"-0o"+l.toString(8).slice(1)},decimal:function(l){return l.toString(10)},hexadecimal:function(l){return l>=0?"0x"+l.toString(16).toUpperCase():"-0x"+l.toString(16).toUpperCase().slice(1)}},defaultStyle:"decimal",styleAliases:{binary:[2,"bin"],octal:[8,"oct"],decimal:[10,"dec"],hexadecimal:[16,"hex"]}}),Xc}var qc,Xd;function Xg(){if(Xd)return qc;Xd=1;const i=xa(),e=ii(),t=new RegExp("^(?:[-+]?(?:[0-9]+)(?:\\.[0-9]*)?(?:[eE][-+]?[0-9]+)?|\\.[0-9]+(?:[eE][-+]?[0-9]+)?|[-+]?\\.(?:inf|Inf|INF)|\\.(?:nan|NaN|NAN))$"),n=new RegExp("^(?:[-+]?\\.(?:inf|Inf|INF)|\\.(?:nan|NaN|NAN))$");function r(l){return l===null||!t.test(l)?!1:isFinite(parseFloat(l,10))?!0:n.test(l)}function s(l){let h=l.toLowerCase();const d=h[0]==="-"?-1:1;return"+-".indexOf(h[0])>=0&&(h=h.slice(1)),h===".inf"?d===1?Number.POSITIVE_INFINITY:Number.NEGATIVE_INFINITY:h===".nan"?NaN:d*parseFloat(h,10)}const o=/^[-+]?[0-9]+e/;function a(l,h){if(isNaN(l))switch(h){case"lowercase":return".nan";case"uppercase":return".NAN";case"camelcase":return".NaN"}else if(Number.POSITIVE_INFINITY===l)switch(h){case"lowercase":return".inf";case"uppercase":return".INF";case"camelcase":return".Inf"}else if(Number.NEGATIVE_INFINITY===l)switch(h){case"lowercase":return"-.inf";case"uppercase":return"-.INF";case"camelcase":return"-.Inf"}else if(i.isNegativeZero(l))return"-0.0";const d=l.toString(10);return o.test(d)?d.replace("e",".e"):d}function c(l){return Object.prototype.toString.call(l)==="[object Number]"&&(l%1!==0||i.isNegativeZero(l))}return qc=new e("tag:yaml.org,2002:float",{kind:"scalar",resolve:r,construct:s,predicate:c,represent:a,defaultStyle:"lowercase"}),qc}var Yc,qd;function qg(){return qd||(qd=1,Yc=Hg().extend({implicit:[Gg(),Vg(),Wg(),Xg()]})),Yc}var $c,Yd;function Yg(){return Yd||(Yd=1,$c=qg()),$c}var Kc,$d;function $g(){if($d)return Kc;$d=1;const i=ii(),e=new RegExp("^([0-9][0-9][0-9][0-9])-([0-9][0-9])-([0-9][0-9])$"),t=new RegExp("^([0-9][0-9][0-9][0-9])-([0-9][0-9]?)-([0-9][0-9]?)(?:[Tt]|[ \\t]+)([0-9][0-9]?):([0-9][0-9]):([0-9][0-9])(?:\\.([0-9]*))?(?:[ \\t]*(Z|([-+])([0-9][0-9]?)(?::([0-9][0-9]))?))?$");function n(o){return o===null?!1:e.exec(o)!==null||t.exec(o)!==null}function r(o){let a=0,c=null,l=e.exec(o);if(l===null&&(l=t.exec(o)),l===null)throw new Error("Date resolve error");const h=+l[1],d=+l[2]-1,f=+l[3];if(!l[4])return new Date(Date.UTC(h,d,f));const p=+l[4],_=+l[5],b=+l[6];if(l[7]){for(a=l[7].slice(0,3);a.length<3;)a+="0";a=+a}if(l[9]){const v=+l[10],S=+(l[11]||0);c=(v*60+S)*6e4,l[9]==="-"&&(c=-c)}const g=new Date(Date.UTC(h,d,f,p,_,b,a));return c&&g.setTime(g.getTime()-c),g}function s(o){return o.toISOString()}return Kc=new i("tag:yaml.org,2002:timestamp",{kind:"scalar",resolve:n,construct:r,instanceOf:Date,represent:s}),Kc}var Zc,Kd;function Kg(){if(Kd)return Zc;Kd=1;const i=ii();function e(t){return t==="<<"||t===null}return Zc=new i("tag:yaml.org,2002:merge",{kind:"scalar",resolve:e}),Zc}var jc,Zd;function Zg(){if(Zd)return jc;Zd=1;const i=ii(),e=`ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/=
\r`;function t(o){if(o===null)return!1;let a=0;const c=o.length,l=e;for(let h=0;h<c;h++){const d=l.indexOf(o.charAt(h));if(!(d>64)){if(d<0)return!1;a+=6}}return a%8===0}function n(o){const a=o.replace(/[\r\n=]/g,""),c=a.length,l=e;let h=0;const d=[];for(let p=0;p<c;p++)p%4===0&&p&&(d.push(h>>16&255),d.push(h>>8&255),d.push(h&255)),h=h<<6|l.indexOf(a.charAt(p));const f=c%4*6;return f===0?(d.push(h>>16&255),d.push(h>>8&255),d.push(h&255)):f===18?(d.push(h>>10&255),d.push(h>>2&255)):f===12&&d.push(h>>4&255),new Uint8Array(d)}function r(o){let a="",c=0;const l=o.length,h=e;for(let f=0;f<l;f++)f%3===0&&f&&(a+=h[c>>18&63],a+=h[c>>12&63],a+=h[c>>6&63],a+=h[c&63]),c=(c<<8)+o[f];const d=l%3;return d===0?(a+=h[c>>18&63],a+=h[c>>12&63],a+=h[c>>6&63],a+=h[c&63]):d===2?(a+=h[c>>10&63],a+=h[c>>4&63],a+=h[c<<2&63],a+=h[64]):d===1&&(a+=h[c>>2&63],a+=h[c<<4&63],a+=h[64],a+=h[64]),a}function s(o){return Object.prototype.toString.call(o)==="[object Uint8Array]"}return jc=new i("tag:yaml.org,2002:binary",{kind:"scalar",resolve:t,construct:n,predicate:s,represent:r}),jc}var Jc,jd;function jg(){if(jd)return Jc;jd=1;const i=ii(),e=Object.prototype.hasOwnProperty,t=Object.prototype.toString;function n(s){if(s===null)return!0;const o={},a=s;for(let c=0,l=a.length;c<l;c+=1){const h=a[c];let d=!1;if(t.call(h)!=="[object Object]")return!1;let f;for(f in h)if(e.call(h,f))if(!d)d=!0;else return!1;if(!d||e.call(o,f))return!1;Object.defineProperty(o,f,{value:!0})}return!0}function r(s){return s!==null?s:[]}return Jc=new i("tag:yaml.org,2002:omap",{kind:"sequence",resolve:n,construct:r}),Jc}var Qc,Jd;function Jg(){if(Jd)return Qc;Jd=1;const i=ii(),e=Object.prototype.toString;function t(r){if(r===null)return!0;const s=r,o=new Array(s.length);for(let a=0,c=s.length;a<c;a+=1){const l=s[a];if(e.call(l)!=="[object Object]")return!1;const h=Object.keys(l);if(h.length!==1)return!1;o[a]=[h[0],l[h[0]]]}return!0}function n(r){if(r===null)return[];const s=r,o=new Array(s.length);for(let a=0,c=s.length;a<c;a+=1){const l=s[a],h=Object.keys(l);o[a]=[h[0],l[h[0]]]}return o}return Qc=new i("tag:yaml.org,2002:pairs",{kind:"sequence",resolve:t,construct:n}),Qc}var eu,Qd;function Qg(){if(Qd)return eu;Qd=1;const i=ii(),e=Object.prototype.hasOwnProperty;function t(r){if(r===null)return!0;const s=r;for(const o in s)if(e.call(s,o)&&s[o]!==null)return!1;return!0}function n(r){return r!==null?r:{}}return eu=new i("tag:yaml.org,2002:set",{kind:"mapping",resolve:t,construct:n}),eu}var tu,ep;function _f(){return ep||(ep=1,tu=Yg().extend({implicit:[$g(),Kg()],explicit:[Zg(),jg(),Jg(),Qg()]})),tu}var tp;function Iv(){if(tp)return Ia;tp=1;const i=xa(),e=ya(),t=Dv(),n=_f(),r=Object.prototype.hasOwnProperty,s=1,o=2,a=3,c=4,l=1,h=2,d=3,f=20,p=256,_=/[\x00-\x08\x0B\x0C\x0E-\x1F\x7F-\x84\x86-\x9F\uFFFE\uFFFF]|[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?:[^\uD800-\uDBFF]|^)[\uDC00-\uDFFF]/,b=/[\x85\u2028\u2029]/,g=/[,\[\]{}]/,v=/^(?:!|!!|![0-9A-Za-z-]+!)$/,S=/^(?:!|[^,\[\]{}])(?:%[0-9a-f]{2}|[0-9a-z\-#;/?:@&=+$,_.!~*'()\[\]])*$/i;function M(u){return Object.prototype.toString.call(u)}function E(u){return u===10||u===13}function C(u){return u===9||u===32}function A(u){return u===9||u===32||u===10||u===13}function m(u){return u===44||u===91||u===93||u===123||u===125}function T(u){if(u>=48&&u<=57)return u-48;const y=u|32;return y>=97&&y<=102?y-97+10:-1}function O(u){return u===120?2:u===117?4:u===85?8:0}function D(u){return u>=48&&u<=57?u-48:-1}function F(u){switch(u){case 48:return"\0";case 97:return"\x07";case 98:return"\b";case 116:return"	";case 9:return"	";case 110:return`
`;case 118:return"\v";case 102:return"\f";case 114:return"\r";case 101:return"\x1B";case 32:return" ";case 34:return'"';case 47:return"/";case 92:return"\\";case 78:return"";case 95:return" ";case 76:return"\u2028";case 80:return"\u2029";default:return""}}function V(u){return u<=65535?String.fromCharCode(u):String.fromCharCode((u-65536>>10)+55296,(u-65536&1023)+56320)}function J(u,y,x){y==="__proto__"?Object.defineProperty(u,y,{configurable:!0,enumerable:!0,writable:!0,value:x}):u[y]=x}const k=new Array(256),q=new Array(256);for(let u=0;u<256;u++)k[u]=F(u)?1:0,q[u]=F(u);function re(u,y){this.input=u,this.filename=y.filename||null,this.schema=y.schema||n,this.onWarning=y.onWarning||null,this.legacy=y.legacy||!1,this.json=y.json||!1,this.listener=y.listener||null,this.maxDepth=typeof y.maxDepth=="number"?y.maxDepth:100,this.maxTotalMergeKeys=typeof y.maxTotalMergeKeys=="number"?y.maxTotalMergeKeys:1e4,this.implicitTypes=this.schema.compiledImplicit,this.typeMap=this.schema.compiledTypeMap,this.length=u.length,this.position=0,this.line=0,this.lineStart=0,this.lineIndent=0,this.depth=0,this.totalMergeKeys=0,this.firstTabInLine=-1,this.documents=[],this.anchorMapTransactions=[]}function $(u,y){const x={name:u.filename,buffer:u.input.slice(0,-1),position:u.position,line:u.line,column:u.position-u.lineStart};return x.snippet=t(x),new e(y,x)}function se(u,y){throw $(u,y)}function ne(u,y){u.onWarning&&u.onWarning.call(null,$(u,y))}function Z(u,y,x){const N=u.anchorMapTransactions;if(N.length!==0){const U=N[N.length-1];r.call(U,y)||(U[y]={existed:r.call(u.anchorMap,y),value:u.anchorMap[y]})}u.anchorMap[y]=x}function ie(u){u.anchorMapTransactions.push(Object.create(null))}function de(u){const y=u.anchorMapTransactions.pop(),x=u.anchorMapTransactions;if(x.length===0)return;const N=x[x.length-1],U=Object.keys(y);for(let z=0,K=U.length;z<K;z+=1){const G=U[z];r.call(N,G)||(N[G]=y[G])}}function he(u){const y=u.anchorMapTransactions.pop(),x=Object.keys(y);for(let N=x.length-1;N>=0;N-=1){const U=y[x[N]];U.existed?u.anchorMap[x[N]]=U.value:delete u.anchorMap[x[N]]}}function ae(u){return{position:u.position,line:u.line,lineStart:u.lineStart,lineIndent:u.lineIndent,firstTabInLine:u.firstTabInLine,tag:u.tag,anchor:u.anchor,kind:u.kind,result:u.result}}function _e(u,y){u.position=y.position,u.line=y.line,u.lineStart=y.lineStart,u.lineIndent=y.lineIndent,u.firstTabInLine=y.firstTabInLine,u.tag=y.tag,u.anchor=y.anchor,u.kind=y.kind,u.result=y.result}const xe={YAML:function(y,x,N){y.version!==null&&se(y,"duplication of %YAML directive"),N.length!==1&&se(y,"YAML directive accepts exactly one argument");const U=/^([0-9]+)\.([0-9]+)$/.exec(N[0]);U===null&&se(y,"ill-formed argument of the YAML directive");const z=parseInt(U[1],10),K=parseInt(U[2],10);z!==1&&se(y,"unacceptable YAML version of the document"),y.version=N[0],y.checkLineBreaks=K<2,K!==1&&K!==2&&ne(y,"unsupported YAML version of the document")},TAG:function(y,x,N){let U;N.length!==2&&se(y,"TAG directive accepts exactly two arguments");const z=N[0];U=N[1],v.test(z)||se(y,"ill-formed tag handle (first argument) of the TAG directive"),r.call(y.tagMap,z)&&se(y,'there is a previously declared suffix for "'+z+'" tag handle'),S.test(U)||se(y,"ill-formed tag prefix (second argument) of the TAG directive");try{U=decodeURIComponent(U)}catch{se(y,"tag prefix is malformed: "+U)}y.tagMap[z]=U}};function me(u,y,x,N){if(y<x){const U=u.input.slice(y,x);if(N)for(let z=0,K=U.length;z<K;z+=1){const G=U.charCodeAt(z);G===9||G>=32&&G<=1114111||se(u,"expected valid JSON character")}else _.test(U)&&se(u,"the stream contains non-printable characters");u.result+=U}}function Me(u){u.totalMergeKeys++,u.maxTotalMergeKeys!==-1&&u.totalMergeKeys>u.maxTotalMergeKeys&&se(u,"merge keys exceeded maxTotalMergeKeys ("+u.maxTotalMergeKeys+")")}function ke(u,y,x,N){i.isObject(x)||se(u,"cannot merge mappings; the provided source object is unacceptable"),Me(u);const U=Object.keys(x);for(let z=0,K=U.length;z<K;z+=1){const G=U[z];Me(u),r.call(y,G)||(J(y,G,x[G]),N[G]=!0)}}function et(u){if(Array.isArray(u)){let y="";for(let x=0;x<u.length;x++){if(x===f||y.length===p)return y+"...";let N=u[x];if(Array.isArray(N))return null;x>0&&(y+=",");const U=p-y.length;if(N==null)N="";else if(typeof N=="object"){const K=M(N);K==="[object Object]"?N="[object Object]":K==="[object Uint8Array]"&&(N="[Binary]")}const z=String(N);if(z.length>U)return y+z.slice(0,U)+"...";y+=z}return y}if(typeof u=="object"&&u!==null){const y=M(u);if(y==="[object Object]")return"[object Object]";if(y==="[object Uint8Array]")return null}return String(u)}function Fe(u,y,x,N,U,z,K,G,Y){const oe=et(U);if(oe===null&&se(u,Array.isArray(U)?"nested arrays are not supported inside keys":"binary keys are not supported"),U=oe,y===null&&(y={}),N==="tag:yaml.org,2002:merge")if(Array.isArray(z)){z.length>100&&se(u,"abnormal merge sequence size");for(let I=0,Q=z.length;I<Q;I+=1)ke(u,y,z[I],x)}else ke(u,y,z,x);else!u.json&&!r.call(x,U)&&r.call(y,U)&&(u.line=K||u.line,u.lineStart=G||u.lineStart,u.position=Y||u.position,se(u,"duplicated mapping key")),J(y,U,z),delete x[U];return y}function rt(u){const y=u.input.charCodeAt(u.position);y===10?u.position++:y===13?(u.position++,u.input.charCodeAt(u.position)===10&&u.position++):se(u,"a line break is expected"),u.line+=1,u.lineStart=u.position,u.firstTabInLine=-1}function Xe(u,y,x){let N=0,U=u.input.charCodeAt(u.position);for(;U!==0;){for(;C(U);)U===9&&u.firstTabInLine===-1&&(u.firstTabInLine=u.position),U=u.input.charCodeAt(++u.position);if(y&&U===35)do U=u.input.charCodeAt(++u.position);while(U!==10&&U!==13&&U!==0);if(E(U))for(rt(u),U=u.input.charCodeAt(u.position),N++,u.lineIndent=0;U===32;)u.lineIndent++,U=u.input.charCodeAt(++u.position);else break}return x!==-1&&N!==0&&u.lineIndent<x&&ne(u,"deficient indentation"),N}function Ze(u){let y=u.position,x=u.input.charCodeAt(y);return!!((x===45||x===46)&&x===u.input.charCodeAt(y+1)&&x===u.input.charCodeAt(y+2)&&(y+=3,x=u.input.charCodeAt(y),x===0||A(x)))}function At(u,y){y===1?u.result+=" ":y>1&&(u.result+=i.repeat(`
`,y-1))}function Rt(u,y,x){let N,U,z,K,G,Y;const oe=u.kind,I=u.result;let Q=u.input.charCodeAt(u.position);if(A(Q)||m(Q)||Q===35||Q===38||Q===42||Q===33||Q===124||Q===62||Q===39||Q===34||Q===37||Q===64||Q===96)return!1;if(Q===63||Q===45){const te=u.input.charCodeAt(u.position+1);if(A(te)||x&&m(te))return!1}for(u.kind="scalar",u.result="",N=U=u.position,z=!1;Q!==0;){if(Q===58){const te=u.input.charCodeAt(u.position+1);if(A(te)||x&&m(te))break}else if(Q===35){const te=u.input.charCodeAt(u.position-1);if(A(te))break}else{if(u.position===u.lineStart&&Ze(u)||x&&m(Q))break;if(E(Q))if(K=u.line,G=u.lineStart,Y=u.lineIndent,Xe(u,!1,-1),u.lineIndent>=y){z=!0,Q=u.input.charCodeAt(u.position);continue}else{u.position=U,u.line=K,u.lineStart=G,u.lineIndent=Y;break}}z&&(me(u,N,U,!1),At(u,u.line-K),N=U=u.position,z=!1),C(Q)||(U=u.position+1),Q=u.input.charCodeAt(++u.position)}return me(u,N,U,!1),u.result?!0:(u.kind=oe,u.result=I,!1)}function It(u,y){let x,N,U=u.input.charCodeAt(u.position);if(U!==39)return!1;for(u.kind="scalar",u.result="",u.position++,x=N=u.position;(U=u.input.charCodeAt(u.position))!==0;)if(U===39)if(me(u,x,u.position,!0),U=u.input.charCodeAt(++u.position),U===39)x=u.position,u.position++,N=u.position;else return!0;else E(U)?(me(u,x,N,!0),At(u,Xe(u,!1,y)),x=N=u.position):u.position===u.lineStart&&Ze(u)?se(u,"unexpected end of the document within a single quoted scalar"):(u.position++,C(U)||(N=u.position));se(u,"unexpected end of the stream within a single quoted scalar")}function bt(u,y){let x,N,U,z=u.input.charCodeAt(u.position);if(z!==34)return!1;for(u.kind="scalar",u.result="",u.position++,x=N=u.position;(z=u.input.charCodeAt(u.position))!==0;){if(z===34)return me(u,x,u.position,!0),u.position++,!0;if(z===92){if(me(u,x,u.position,!0),z=u.input.charCodeAt(++u.position),E(z))Xe(u,!1,y);else if(z<256&&k[z])u.result+=q[z],u.position++;else if((U=O(z))>0){let K=U,G=0;for(;K>0;K--)z=u.input.charCodeAt(++u.position),(U=T(z))>=0?G=(G<<4)+U:se(u,"expected hexadecimal character");u.result+=V(G),u.position++}else se(u,"unknown escape sequence");x=N=u.position}else E(z)?(me(u,x,N,!0),At(u,Xe(u,!1,y)),x=N=u.position):u.position===u.lineStart&&Ze(u)?se(u,"unexpected end of the document within a double quoted scalar"):(u.position++,C(z)||(N=u.position))}se(u,"unexpected end of the stream within a double quoted scalar")}function rn(u,y){let x=!0,N,U,z;const K=u.tag;let G;const Y=u.anchor;let oe,I,Q,te;const ye=Object.create(null);let pe,ve,Ee,Ue=u.input.charCodeAt(u.position);if(Ue===91)oe=93,te=!1,G=[];else if(Ue===123)oe=125,te=!0,G={};else return!1;for(u.anchor!==null&&Z(u,u.anchor,G),Ue=u.input.charCodeAt(++u.position);Ue!==0;){if(Xe(u,!0,y),Ue=u.input.charCodeAt(u.position),Ue===oe)return u.position++,u.tag=K,u.anchor=Y,u.kind=te?"mapping":"sequence",u.result=G,!0;if(x?Ue===44&&se(u,"expected the node content, but found ','"):se(u,"missed comma between flow collection entries"),ve=pe=Ee=null,I=Q=!1,Ue===63){const Se=u.input.charCodeAt(u.position+1);A(Se)&&(I=Q=!0,u.position++,Xe(u,!0,y))}N=u.line,U=u.lineStart,z=u.position,je(u,y,s,!1,!0),ve=u.tag,pe=u.result,Xe(u,!0,y),Ue=u.input.charCodeAt(u.position),(Q||u.line===N)&&Ue===58&&(I=!0,Ue=u.input.charCodeAt(++u.position),Xe(u,!0,y),je(u,y,s,!1,!0),Ee=u.result),te?Fe(u,G,ye,ve,pe,Ee,N,U,z):I?G.push(Fe(u,null,ye,ve,pe,Ee,N,U,z)):G.push(pe),Xe(u,!0,y),Ue=u.input.charCodeAt(u.position),Ue===44?(x=!0,Ue=u.input.charCodeAt(++u.position)):x=!1}se(u,"unexpected end of the stream within a flow collection")}function ft(u,y){let x,N=l,U=!1,z=!1,K=y,G=0,Y=!1,oe,I=u.input.charCodeAt(u.position);if(I===124)x=!1;else if(I===62)x=!0;else return!1;for(u.kind="scalar",u.result="";I!==0;)if(I=u.input.charCodeAt(++u.position),I===43||I===45)l===N?N=I===43?d:h:se(u,"repeat of a chomping mode identifier");else if((oe=D(I))>=0)oe===0?se(u,"bad explicit indentation width of a block scalar; it cannot be less than one"):z?se(u,"repeat of an indentation width identifier"):(K=y+oe-1,z=!0);else break;if(C(I)){do I=u.input.charCodeAt(++u.position);while(C(I));if(I===35)do I=u.input.charCodeAt(++u.position);while(!E(I)&&I!==0)}for(;I!==0;){for(rt(u),u.lineIndent=0,I=u.input.charCodeAt(u.position);(!z||u.lineIndent<K)&&I===32;)u.lineIndent++,I=u.input.charCodeAt(++u.position);if(!z&&u.lineIndent>K&&(K=u.lineIndent),E(I)){G++;continue}if(!z&&K===0&&se(u,"missing indentation for block scalar"),u.lineIndent<K){N===d?u.result+=i.repeat(`
`,U?1+G:G):N===l&&U&&(u.result+=`
`);break}x?C(I)?(Y=!0,u.result+=i.repeat(`
`,U?1+G:G)):Y?(Y=!1,u.result+=i.repeat(`
`,G+1)):G===0?U&&(u.result+=" "):u.result+=i.repeat(`
`,G):u.result+=i.repeat(`
`,U?1+G:G),U=!0,z=!0,G=0;const Q=u.position;for(;!E(I)&&I!==0;)I=u.input.charCodeAt(++u.position);me(u,Q,u.position,!1)}return!0}function Xt(u,y){const x=u.tag,N=u.anchor,U=[];let z=!1;if(u.firstTabInLine!==-1)return!1;u.anchor!==null&&Z(u,u.anchor,U);let K=u.input.charCodeAt(u.position);for(;K!==0&&(u.firstTabInLine!==-1&&(u.position=u.firstTabInLine,se(u,"tab characters must not be used in indentation")),K===45);){const G=u.input.charCodeAt(u.position+1);if(!A(G))break;if(z=!0,u.position++,Xe(u,!0,-1)&&u.lineIndent<=y){U.push(null),K=u.input.charCodeAt(u.position);continue}const Y=u.line;if(je(u,y,a,!1,!0),U.push(u.result),Xe(u,!0,-1),K=u.input.charCodeAt(u.position),(u.line===Y||u.lineIndent>y)&&K!==0)se(u,"bad indentation of a sequence entry");else if(u.lineIndent<y)break}return z?(u.tag=x,u.anchor=N,u.kind="sequence",u.result=U,!0):!1}function Bt(u,y,x){let N,U,z,K;const G=u.tag,Y=u.anchor,oe={},I=Object.create(null);let Q=null,te=null,ye=null,pe=!1,ve=!1;if(u.firstTabInLine!==-1)return!1;u.anchor!==null&&Z(u,u.anchor,oe);let Ee=u.input.charCodeAt(u.position);for(;Ee!==0;){!pe&&u.firstTabInLine!==-1&&(u.position=u.firstTabInLine,se(u,"tab characters must not be used in indentation"));const Ue=u.input.charCodeAt(u.position+1),Se=u.line;if((Ee===63||Ee===58)&&A(Ue))Ee===63?(pe&&(Fe(u,oe,I,Q,te,null,U,z,K),Q=te=ye=null),ve=!0,pe=!0,N=!0):pe?(pe=!1,N=!0):se(u,"incomplete explicit mapping pair; a key node is missed; or followed by a non-tabulated empty line"),u.position+=1,Ee=Ue;else{if(U=u.line,z=u.lineStart,K=u.position,!je(u,x,o,!1,!0))break;if(u.line===Se){for(Ee=u.input.charCodeAt(u.position);C(Ee);)Ee=u.input.charCodeAt(++u.position);if(Ee===58)Ee=u.input.charCodeAt(++u.position),A(Ee)||se(u,"a whitespace character is expected after the key-value separator within a block mapping"),pe&&(Fe(u,oe,I,Q,te,null,U,z,K),Q=te=ye=null),ve=!0,pe=!1,N=!1,Q=u.tag,te=u.result;else if(ve)se(u,"can not read an implicit mapping pair; a colon is missed");else return u.tag=G,u.anchor=Y,!0}else if(ve)se(u,"can not read a block mapping entry; a multiline key may not be an implicit key");else return u.tag=G,u.anchor=Y,!0}if((u.line===Se||u.lineIndent>y)&&(pe&&(U=u.line,z=u.lineStart,K=u.position),je(u,y,c,!0,N)&&(pe?te=u.result:ye=u.result),pe||(Fe(u,oe,I,Q,te,ye,U,z,K),Q=te=ye=null),Xe(u,!0,-1),Ee=u.input.charCodeAt(u.position)),(u.line===Se||u.lineIndent>y)&&Ee!==0)se(u,"bad indentation of a mapping entry");else if(u.lineIndent<y)break}return pe&&Fe(u,oe,I,Q,te,null,U,z,K),ve&&(u.tag=G,u.anchor=Y,u.kind="mapping",u.result=oe),ve}function qt(u){let y=!1,x=!1,N,U,z=u.input.charCodeAt(u.position);if(z!==33)return!1;u.tag!==null&&se(u,"duplication of a tag property"),z=u.input.charCodeAt(++u.position),z===60?(y=!0,z=u.input.charCodeAt(++u.position)):z===33?(x=!0,N="!!",z=u.input.charCodeAt(++u.position)):N="!";let K=u.position;if(y){do z=u.input.charCodeAt(++u.position);while(z!==0&&z!==62);u.position<u.length?(U=u.input.slice(K,u.position),z=u.input.charCodeAt(++u.position)):se(u,"unexpected end of the stream within a verbatim tag")}else{for(;z!==0&&!A(z);)z===33&&(x?se(u,"tag suffix cannot contain exclamation marks"):(N=u.input.slice(K-1,u.position+1),v.test(N)||se(u,"named tag handle cannot contain such characters"),x=!0,K=u.position+1)),z=u.input.charCodeAt(++u.position);U=u.input.slice(K,u.position),g.test(U)&&se(u,"tag suffix cannot contain flow indicator characters")}U&&!S.test(U)&&se(u,"tag name cannot contain such characters: "+U);try{U=decodeURIComponent(U)}catch{se(u,"tag name is malformed: "+U)}return y?u.tag=U:r.call(u.tagMap,N)?u.tag=u.tagMap[N]+U:N==="!"?u.tag="!"+U:N==="!!"?u.tag="tag:yaml.org,2002:"+U:se(u,'undeclared tag handle "'+N+'"'),!0}function W(u){let y=u.input.charCodeAt(u.position);if(y!==38)return!1;u.anchor!==null&&se(u,"duplication of an anchor property"),y=u.input.charCodeAt(++u.position);const x=u.position;for(;y!==0&&!A(y)&&!m(y);)y=u.input.charCodeAt(++u.position);return u.position===x&&se(u,"name of an anchor node must contain at least one character"),u.anchor=u.input.slice(x,u.position),!0}function Ae(u){let y=u.input.charCodeAt(u.position);if(y!==42)return!1;y=u.input.charCodeAt(++u.position);const x=u.position;for(;y!==0&&!A(y)&&!m(y);)y=u.input.charCodeAt(++u.position);u.position===x&&se(u,"name of an alias node must contain at least one character");const N=u.input.slice(x,u.position);return r.call(u.anchorMap,N)||se(u,'unidentified alias "'+N+'"'),u.result=u.anchorMap[N],Xe(u,!0,-1),!0}function Ke(u,y,x,N){const U=ae(u);return ie(u),_e(u,y),u.tag=null,u.anchor=null,u.kind=null,u.result=null,Bt(u,x,N)&&u.kind==="mapping"?(de(u),!0):(he(u),_e(u,U),!1)}function je(u,y,x,N,U){let z,K,G=1,Y=!1,oe=!1,I=null,Q,te,ye;u.depth>=u.maxDepth&&se(u,"nesting exceeded maxDepth ("+u.maxDepth+")"),u.depth+=1,u.listener!==null&&u.listener("open",u),u.tag=null,u.anchor=null,u.kind=null,u.result=null;const pe=z=K=c===x||a===x;if(N&&Xe(u,!0,-1)&&(Y=!0,u.lineIndent>y?G=1:u.lineIndent===y?G=0:u.lineIndent<y&&(G=-1)),G===1)for(;;){const ve=u.input.charCodeAt(u.position),Ee=ae(u);if(Y&&(ve===33&&u.tag!==null||ve===38&&u.anchor!==null)||!qt(u)&&!W(u))break;I===null&&(I=Ee),Xe(u,!0,-1)?(Y=!0,K=pe,u.lineIndent>y?G=1:u.lineIndent===y?G=0:u.lineIndent<y&&(G=-1)):K=!1}if(K&&(K=Y||U),G===1||c===x)if(s===x||o===x?te=y:te=y+1,ye=u.position-u.lineStart,G===1)if(K&&(Xt(u,ye)||Bt(u,ye,te))||rn(u,te))oe=!0;else{const ve=u.input.charCodeAt(u.position);I!==null&&pe&&!K&&ve!==124&&ve!==62&&Ke(u,I,I.position-I.lineStart,te)||z&&ft(u,te)||It(u,te)||bt(u,te)?oe=!0:Ae(u)?(oe=!0,(u.tag!==null||u.anchor!==null)&&se(u,"alias node should not have any properties")):Rt(u,te,s===x)&&(oe=!0,u.tag===null&&(u.tag="?")),u.anchor!==null&&Z(u,u.anchor,u.result)}else G===0&&(oe=K&&Xt(u,ye));if(u.tag===null)u.anchor!==null&&Z(u,u.anchor,u.result);else if(u.tag==="?"){u.result!==null&&u.kind!=="scalar"&&se(u,'unacceptable node kind for !<?> tag; it should be "scalar", not "'+u.kind+'"');for(let ve=0,Ee=u.implicitTypes.length;ve<Ee;ve+=1)if(Q=u.implicitTypes[ve],Q.resolve(u.result)){u.result=Q.construct(u.result),u.tag=Q.tag,u.anchor!==null&&Z(u,u.anchor,u.result);break}}else if(u.tag!=="!"){if(r.call(u.typeMap[u.kind||"fallback"],u.tag))Q=u.typeMap[u.kind||"fallback"][u.tag];else{Q=null;const ve=u.typeMap.multi[u.kind||"fallback"];for(let Ee=0,Ue=ve.length;Ee<Ue;Ee+=1)if(u.tag.slice(0,ve[Ee].tag.length)===ve[Ee].tag){Q=ve[Ee];break}}Q||se(u,"unknown tag !<"+u.tag+">"),u.result!==null&&Q.kind!==u.kind&&se(u,"unacceptable node kind for !<"+u.tag+'> tag; it should be "'+Q.kind+'", not "'+u.kind+'"'),Q.resolve(u.result,u.tag)?(u.result=Q.construct(u.result,u.tag),u.anchor!==null&&Z(u,u.anchor,u.result)):se(u,"cannot resolve a node with !<"+u.tag+"> explicit tag")}return u.listener!==null&&u.listener("close",u),u.depth-=1,u.tag!==null||u.anchor!==null||oe}function we(u){const y=u.position;let x=!1,N;for(u.version=null,u.checkLineBreaks=u.legacy,u.tagMap=Object.create(null),u.anchorMap=Object.create(null);(N=u.input.charCodeAt(u.position))!==0&&(Xe(u,!0,-1),N=u.input.charCodeAt(u.position),!(u.lineIndent>0||N!==37));){x=!0,N=u.input.charCodeAt(++u.position);let U=u.position;for(;N!==0&&!A(N);)N=u.input.charCodeAt(++u.position);const z=u.input.slice(U,u.position),K=[];for(z.length<1&&se(u,"directive name must not be less than one character in length");N!==0;){for(;C(N);)N=u.input.charCodeAt(++u.position);if(N===35){do N=u.input.charCodeAt(++u.position);while(N!==0&&!E(N));break}if(E(N))break;for(U=u.position;N!==0&&!A(N);)N=u.input.charCodeAt(++u.position);K.push(u.input.slice(U,u.position))}N!==0&&rt(u),r.call(xe,z)?xe[z](u,z,K):ne(u,'unknown document directive "'+z+'"')}if(Xe(u,!0,-1),u.lineIndent===0&&u.input.charCodeAt(u.position)===45&&u.input.charCodeAt(u.position+1)===45&&u.input.charCodeAt(u.position+2)===45?(u.position+=3,Xe(u,!0,-1)):x&&se(u,"directives end mark is expected"),je(u,u.lineIndent-1,c,!1,!0),Xe(u,!0,-1),u.checkLineBreaks&&b.test(u.input.slice(y,u.position))&&ne(u,"non-ASCII line breaks are interpreted as content"),u.documents.push(u.result),u.position===u.lineStart&&Ze(u)){u.input.charCodeAt(u.position)===46&&(u.position+=3,Xe(u,!0,-1));return}u.position<u.length-1&&se(u,"end of the stream or a document separator is expected")}function St(u,y){u=String(u),y=y||{},u.length!==0&&(u.charCodeAt(u.length-1)!==10&&u.charCodeAt(u.length-1)!==13&&(u+=`
`),u.charCodeAt(0)===65279&&(u=u.slice(1)));const x=new re(u,y),N=u.indexOf("\0");for(N!==-1&&(x.position=N,se(x,"null byte is not allowed in input")),x.input+="\0";x.input.charCodeAt(x.position)===32;)x.lineIndent+=1,x.position+=1;for(;x.position<x.length-1;)we(x);return x.documents}function Ne(u,y,x){y!==null&&typeof y=="object"&&typeof x>"u"&&(x=y,y=null);const N=St(u,x);if(typeof y!="function")return N;for(let U=0,z=N.length;U<z;U+=1)y(N[U])}function Ye(u,y){const x=St(u,y);if(x.length!==0){if(x.length===1)return x[0];throw new e("expected a single document in the stream, but found more")}}return Ia.loadAll=Ne,Ia.load=Ye,Ia}var nu={},np;function Nv(){if(np)return nu;np=1;const i=xa(),e=ya(),t=_f(),n=Object.prototype.toString,r=Object.prototype.hasOwnProperty,s=65279,o=9,a=10,c=13,l=32,h=33,d=34,f=35,p=37,_=38,b=39,g=42,v=44,S=45,M=58,E=61,C=62,A=63,m=64,T=91,O=93,D=96,F=123,V=124,J=125,k={};k[0]="\\0",k[7]="\\a",k[8]="\\b",k[9]="\\t",k[10]="\\n",k[11]="\\v",k[12]="\\f",k[13]="\\r",k[27]="\\e",k[34]='\\"',k[92]="\\\\",k[133]="\\N",k[160]="\\_",k[8232]="\\L",k[8233]="\\P";const q=["y","Y","yes","Yes","YES","on","On","ON","n","N","no","No","NO","off","Off","OFF"],re=/^[-+]?[0-9_]+(?::[0-9_]+)+(?:\.[0-9_]*)?$/;function $(x,N){if(N===null)return{};const U={},z=Object.keys(N);for(let K=0,G=z.length;K<G;K+=1){let Y=z[K],oe=String(N[Y]);Y.slice(0,2)==="!!"&&(Y="tag:yaml.org,2002:"+Y.slice(2));const I=x.compiledTypeMap.fallback[Y];I&&r.call(I.styleAliases,oe)&&(oe=I.styleAliases[oe]),U[Y]=oe}return U}function se(x){let N,U;const z=x.toString(16).toUpperCase();if(x<=255)N="x",U=2;else if(x<=65535)N="u",U=4;else if(x<=4294967295)N="U",U=8;else throw new e("code point within a string may not be greater than 0xFFFFFFFF");return"\\"+N+i.repeat("0",U-z.length)+z}const ne=1,Z=2;function ie(x){this.schema=x.schema||t,this.indent=Math.max(1,x.indent||2),this.noArrayIndent=x.noArrayIndent||!1,this.skipInvalid=x.skipInvalid||!1,this.flowLevel=i.isNothing(x.flowLevel)?-1:x.flowLevel,this.styleMap=$(this.schema,x.styles||null),this.sortKeys=x.sortKeys||!1,this.lineWidth=x.lineWidth||80,this.noRefs=x.noRefs||!1,this.noCompatMode=x.noCompatMode||!1,this.condenseFlow=x.condenseFlow||!1,this.quotingType=x.quotingType==='"'?Z:ne,this.forceQuotes=x.forceQuotes||!1,this.replacer=typeof x.replacer=="function"?x.replacer:null,this.implicitTypes=this.schema.compiledImplicit,this.explicitTypes=this.schema.compiledExplicit,this.tag=null,this.result="",this.duplicates=[],this.usedDuplicates=null}function de(x,N){const U=i.repeat(" ",N);let z=0,K="";const G=x.length;for(;z<G;){let Y;const oe=x.indexOf(`
`,z);oe===-1?(Y=x.slice(z),z=G):(Y=x.slice(z,oe+1),z=oe+1),Y.length&&Y!==`
`&&(K+=U),K+=Y}return K}function he(x,N){return`
`+i.repeat(" ",x.indent*N)}function ae(x,N){for(let U=0,z=x.implicitTypes.length;U<z;U+=1)if(x.implicitTypes[U].resolve(N))return!0;return!1}function _e(x){return x===l||x===o}function xe(x){return x>=32&&x<=126||x>=161&&x<=55295&&x!==8232&&x!==8233||x>=57344&&x<=65533&&x!==s||x>=65536&&x<=1114111}function me(x){return xe(x)&&x!==s&&x!==c&&x!==a}function Me(x,N,U){const z=me(x),K=z&&!_e(x);return(U?z:z&&x!==v&&x!==T&&x!==O&&x!==F&&x!==J)&&x!==f&&!(N===M&&!K)||me(N)&&!_e(N)&&x===f||N===M&&K}function ke(x){return xe(x)&&x!==s&&!_e(x)&&x!==S&&x!==A&&x!==M&&x!==v&&x!==T&&x!==O&&x!==F&&x!==J&&x!==f&&x!==_&&x!==g&&x!==h&&x!==V&&x!==E&&x!==C&&x!==b&&x!==d&&x!==p&&x!==m&&x!==D}function et(x){return!_e(x)&&x!==M}function Fe(x,N){const U=x.charCodeAt(N);let z;return U>=55296&&U<=56319&&N+1<x.length&&(z=x.charCodeAt(N+1),z>=56320&&z<=57343)?(U-55296)*1024+z-56320+65536:U}function rt(x){return/^\n* /.test(x)}const Xe=1,Ze=2,At=3,Rt=4,It=5;function bt(x,N,U,z,K,G,Y,oe){let I,Q=0,te=null,ye=!1,pe=!1;const ve=z!==-1;let Ee=-1,Ue=ke(Fe(x,0))&&et(Fe(x,x.length-1));if(N||Y)for(I=0;I<x.length;Q>=65536?I+=2:I++){if(Q=Fe(x,I),!xe(Q))return It;Ue=Ue&&Me(Q,te,oe),te=Q}else{for(I=0;I<x.length;Q>=65536?I+=2:I++){if(Q=Fe(x,I),Q===a)ye=!0,ve&&(pe=pe||I-Ee-1>z&&x[Ee+1]!==" ",Ee=I);else if(!xe(Q))return It;Ue=Ue&&Me(Q,te,oe),te=Q}pe=pe||ve&&I-Ee-1>z&&x[Ee+1]!==" "}return!ye&&!pe?Ue&&!Y&&!K(x)?Xe:G===Z?It:Ze:U>9&&rt(x)?It:Y?G===Z?It:Ze:pe?Rt:At}function rn(x,N,U,z,K){x.dump=(function(){if(N.length===0)return x.quotingType===Z?'""':"''";if(!x.noCompatMode&&(q.indexOf(N)!==-1||re.test(N)))return x.quotingType===Z?'"'+N+'"':"'"+N+"'";const G=x.indent*Math.max(1,U),Y=x.lineWidth===-1?-1:Math.max(Math.min(x.lineWidth,40),x.lineWidth-G),oe=z||x.flowLevel>-1&&U>=x.flowLevel;function I(Q){return ae(x,Q)}switch(bt(N,oe,x.indent,Y,I,x.quotingType,x.forceQuotes&&!z,K)){case Xe:return N;case Ze:return"'"+N.replace(/'/g,"''")+"'";case At:return"|"+ft(N,x.indent)+Xt(de(N,G));case Rt:return">"+ft(N,x.indent)+Xt(de(Bt(N,Y),G));case It:return'"'+W(N)+'"';default:throw new e("impossible error: invalid scalar style")}})()}function ft(x,N){const U=rt(x)?String(N):"",z=x[x.length-1]===`
`,G=z&&(x[x.length-2]===`
`||x===`
`)?"+":z?"":"-";return U+G+`
`}function Xt(x){return x[x.length-1]===`
`?x.slice(0,-1):x}function Bt(x,N){const U=/(\n+)([^\n]*)/g;let z=(function(){let oe=x.indexOf(`
`);return oe=oe!==-1?oe:x.length,U.lastIndex=oe,qt(x.slice(0,oe),N)})(),K=x[0]===`
`||x[0]===" ",G,Y;for(;Y=U.exec(x);){const oe=Y[1],I=Y[2];G=I[0]===" ",z+=oe+(!K&&!G&&I!==""?`
`:"")+qt(I,N),K=G}return z}function qt(x,N){if(x===""||x[0]===" ")return x;const U=/ [^ ]/g;let z,K=0,G,Y=0,oe=0,I="";for(;z=U.exec(x);)oe=z.index,oe-K>N&&(G=Y>K?Y:oe,I+=`
`+x.slice(K,G),K=G+1),Y=oe;return I+=`
`,x.length-K>N&&Y>K?I+=x.slice(K,Y)+`
`+x.slice(Y+1):I+=x.slice(K),I.slice(1)}function W(x){let N="",U=0;for(let z=0;z<x.length;U>=65536?z+=2:z++){U=Fe(x,z);const K=k[U];!K&&xe(U)?(N+=x[z],U>=65536&&(N+=x[z+1])):N+=K||se(U)}return N}function Ae(x,N,U){let z="";const K=x.tag;for(let G=0,Y=U.length;G<Y;G+=1){let oe=U[G];x.replacer&&(oe=x.replacer.call(U,String(G),oe)),(Ne(x,N,oe,!1,!1)||typeof oe>"u"&&Ne(x,N,null,!1,!1))&&(z!==""&&(z+=","+(x.condenseFlow?"":" ")),z+=x.dump)}x.tag=K,x.dump="["+z+"]"}function Ke(x,N,U,z){let K="";const G=x.tag;for(let Y=0,oe=U.length;Y<oe;Y+=1){let I=U[Y];x.replacer&&(I=x.replacer.call(U,String(Y),I)),(Ne(x,N+1,I,!0,!0,!1,!0)||typeof I>"u"&&Ne(x,N+1,null,!0,!0,!1,!0))&&((!z||K!=="")&&(K+=he(x,N)),x.dump&&a===x.dump.charCodeAt(0)?K+="-":K+="- ",K+=x.dump)}x.tag=G,x.dump=K||"[]"}function je(x,N,U){let z="";const K=x.tag,G=Object.keys(U);for(let Y=0,oe=G.length;Y<oe;Y+=1){let I="";z!==""&&(I+=", "),x.condenseFlow&&(I+='"');const Q=G[Y];let te=U[Q];x.replacer&&(te=x.replacer.call(U,Q,te)),Ne(x,N,Q,!1,!1)&&(x.dump.length>1024&&(I+="? "),I+=x.dump+(x.condenseFlow?'"':"")+":"+(x.condenseFlow?"":" "),Ne(x,N,te,!1,!1)&&(I+=x.dump,z+=I))}x.tag=K,x.dump="{"+z+"}"}function we(x,N,U,z){let K="";const G=x.tag,Y=Object.keys(U);if(x.sortKeys===!0)Y.sort();else if(typeof x.sortKeys=="function")Y.sort(x.sortKeys);else if(x.sortKeys)throw new e("sortKeys must be a boolean or a function");for(let oe=0,I=Y.length;oe<I;oe+=1){let Q="";(!z||K!=="")&&(Q+=he(x,N));const te=Y[oe];let ye=U[te];if(x.replacer&&(ye=x.replacer.call(U,te,ye)),!Ne(x,N+1,te,!0,!0,!0))continue;const pe=x.tag!==null&&x.tag!=="?"||x.dump&&x.dump.length>1024;pe&&(x.dump&&a===x.dump.charCodeAt(0)?Q+="?":Q+="? "),Q+=x.dump,pe&&(Q+=he(x,N)),Ne(x,N+1,ye,!0,pe)&&(x.dump&&a===x.dump.charCodeAt(0)?Q+=":":Q+=": ",Q+=x.dump,K+=Q)}x.tag=G,x.dump=K||"{}"}function St(x,N,U){const z=U?x.explicitTypes:x.implicitTypes;for(let K=0,G=z.length;K<G;K+=1){const Y=z[K];if((Y.instanceOf||Y.predicate)&&(!Y.instanceOf||typeof N=="object"&&N instanceof Y.instanceOf)&&(!Y.predicate||Y.predicate(N))){if(U?Y.multi&&Y.representName?x.tag=Y.representName(N):x.tag=Y.tag:x.tag="?",Y.represent){const oe=x.styleMap[Y.tag]||Y.defaultStyle;let I;if(n.call(Y.represent)==="[object Function]")I=Y.represent(N,oe);else if(r.call(Y.represent,oe))I=Y.represent[oe](N,oe);else throw new e("!<"+Y.tag+'> tag resolver accepts not "'+oe+'" style');x.dump=I}return!0}}return!1}function Ne(x,N,U,z,K,G,Y){x.tag=null,x.dump=U,St(x,U,!1)||St(x,U,!0);const oe=n.call(x.dump),I=z;z&&(z=x.flowLevel<0||x.flowLevel>N);const Q=oe==="[object Object]"||oe==="[object Array]";let te,ye;if(Q&&(te=x.duplicates.indexOf(U),ye=te!==-1),(x.tag!==null&&x.tag!=="?"||ye||x.indent!==2&&N>0)&&(K=!1),ye&&x.usedDuplicates[te])x.dump="*ref_"+te;else{if(Q&&ye&&!x.usedDuplicates[te]&&(x.usedDuplicates[te]=!0),oe==="[object Object]")z&&Object.keys(x.dump).length!==0?(we(x,N,x.dump,K),ye&&(x.dump="&ref_"+te+x.dump)):(je(x,N,x.dump),ye&&(x.dump="&ref_"+te+" "+x.dump));else if(oe==="[object Array]")z&&x.dump.length!==0?(x.noArrayIndent&&!Y&&N>0?Ke(x,N-1,x.dump,K):Ke(x,N,x.dump,K),ye&&(x.dump="&ref_"+te+x.dump)):(Ae(x,N,x.dump),ye&&(x.dump="&ref_"+te+" "+x.dump));else if(oe==="[object String]")x.tag!=="?"&&rn(x,x.dump,N,G,I);else{if(oe==="[object Undefined]")return!1;if(x.skipInvalid)return!1;throw new e("unacceptable kind of an object to dump "+oe)}if(x.tag!==null&&x.tag!=="?"){let pe=encodeURI(x.tag[0]==="!"?x.tag.slice(1):x.tag).replace(/!/g,"%21");x.tag[0]==="!"?pe="!"+pe:pe.slice(0,18)==="tag:yaml.org,2002:"?pe="!!"+pe.slice(18):pe="!<"+pe+">",x.dump=pe+" "+x.dump}}return!0}function Ye(x,N){const U=[],z=[];u(x,U,z);const K=z.length;for(let G=0;G<K;G+=1)N.duplicates.push(U[z[G]]);N.usedDuplicates=new Array(K)}function u(x,N,U){if(x!==null&&typeof x=="object"){const z=N.indexOf(x);if(z!==-1)U.indexOf(z)===-1&&U.push(z);else if(N.push(x),Array.isArray(x))for(let K=0,G=x.length;K<G;K+=1)u(x[K],N,U);else{const K=Object.keys(x);for(let G=0,Y=K.length;G<Y;G+=1)u(x[K[G]],N,U)}}}function y(x,N){N=N||{};const U=new ie(N);U.noRefs||Ye(x,U);let z=x;return U.replacer&&(z=U.replacer.call({"":z},"",z)),Ne(U,0,z,!0,!0)?U.dump+`
`:""}return nu.dump=y,nu}var ip;function Uv(){if(ip)return Vn;ip=1;const i=Iv(),e=Nv();function t(n,r){return function(){throw new Error("Function yaml."+n+" is removed in js-yaml 4. Use yaml."+r+" instead, which is now safe by default.")}}return Vn.Type=ii(),Vn.Schema=Og(),Vn.FAILSAFE_SCHEMA=Hg(),Vn.JSON_SCHEMA=qg(),Vn.CORE_SCHEMA=Yg(),Vn.DEFAULT_SCHEMA=_f(),Vn.load=i.load,Vn.loadAll=i.loadAll,Vn.dump=e.dump,Vn.YAMLException=ya(),Vn.types={binary:Zg(),float:Xg(),map:zg(),null:Gg(),pairs:Jg(),set:Qg(),timestamp:$g(),bool:Vg(),int:Wg(),merge:Kg(),omap:jg(),seq:Bg(),str:kg()},Vn.safeLoad=t("safeLoad","load"),Vn.safeLoadAll=t("safeLoadAll","loadAll"),Vn.safeDump=t("safeDump","dump"),Vn}var Fv=Uv();const Vl=Lv(Fv),{Type:fA,Schema:dA,FAILSAFE_SCHEMA:pA,JSON_SCHEMA:mA,CORE_SCHEMA:gA,DEFAULT_SCHEMA:_A,load:vA,loadAll:xA,dump:yA,YAMLException:SA,types:MA,safeLoad:bA,safeLoadAll:EA,safeDump:wA}=Vl;function Tl(i,e){return e==="json"?JSON.stringify(i,null,2)+`
`:Vl.dump(i,{noRefs:!0,lineWidth:120,flowLevel:3,sortKeys:!1})}class ha extends Error{constructor(e,t=null){super(e),this.line=t}line}function Wl(i,e){const t=e??(/^\s*[{[]/.test(i)?"json":"yaml");let n;try{n=t==="json"?JSON.parse(i):Vl.load(i,{schema:Vl.JSON_SCHEMA})}catch(r){const s=r;throw new ha(s.message.split(`
`)[0],s.mark?s.mark.line+1:null)}if(!n||typeof n!="object"||Array.isArray(n))throw new ha("a ride file is a mapping (format, name, keyframes, …)");return n}function lh(i,e){if(i.n===0)return 0;const t=Math.round((e-i.t[0])*i.rateHz);return Math.max(0,Math.min(i.n-1,t))}function Ov(i,e,t,n){const r=lh(i,t),s=lh(i,n);if(s<=r)return null;const[o,a,c]=i.pos;let l=1/0,h=-1;for(let d=r;d<=s;d++){const f=(o[d]-e[0])**2+(a[d]-e[1])**2+(c[d]-e[2])**2;f<l&&(l=f,h=d)}return h<0?null:i.t[h]}const pi=(i,e=3)=>typeof i=="number"&&Number.isFinite(i)?i.toFixed(e):"—";function kv({store:i}){const e=i.compileState,t=i.track,n=e.phase==="saving"||e.phase==="queued"||e.phase==="running",r=e.summary,s=r?.verification,o=s?.safety,a=s?.safe_stop,c=e.phase==="verified"&&!i.plannedSegments;return R("section",{class:"card compile","aria-label":"Compile",children:[R("div",{class:"row",children:[R("h2",{style:{margin:0},children:"Compile"}),e.phase==="idle"&&R("span",{class:"muted",children:"Compile plans the timing, checks every limit at the output rate and verifies the track independently."}),n&&R("div",{class:"progress",role:"status",children:[R("progress",{max:1,value:e.progress,"aria-label":"Compile progress"}),R("span",{class:"stage mono","data-stage":e.stage,children:e.stage||e.phase}),R("span",{class:"muted",children:[Math.round(e.progress*100)," %"]}),e.job&&R("button",{class:"small",onClick:()=>i.cancelCompile(),children:"Cancel"})]}),e.phase==="verified"&&R("span",{class:"verified","data-testid":"verified",children:"verified"}),e.phase==="verified"&&e.job?.reused_from&&R("span",{class:"muted",children:"(the same revision, rig and planner: the earlier verified track)"}),c&&R("span",{class:"muted",children:"· the ride was edited since this compile"}),(e.phase==="failed"||e.phase==="error"||e.phase==="cancelled")&&R("span",{class:"failed","data-testid":"compile-failed",children:e.phase==="cancelled"?"cancelled":"not feasible"}),R("span",{class:"spacer"}),i.trackLoading&&R("span",{class:"muted",children:["Loading the track: ",i.trackLoading.stage," ",Math.round(i.trackLoading.fraction*100)," %"]}),t&&R(or,{children:[R("a",{href:t.url,download:`${t.fileName}.mcap`,"data-sha256":t.sha256,title:`sha256 ${t.sha256}`,children:"Download MCAP"}),R("span",{class:t.sha256===t.etag?"ok":"bad",title:"the file's sha256 against the service's ETag",children:t.sha256===t.etag?"sha256 = ETag ✓":"sha256 ≠ ETag"}),R("a",{href:t.reportUrl,download:`${t.fileName}.verification.json`,children:"Download report"})]})]}),e.phase==="verified"&&r&&R(or,{children:[R("div",{class:"summary","data-testid":"summary",children:[R("div",{children:[R("b",{children:"Duration"}),pi(r.duration_s,3)," s · ",r.samples," samples"]}),R("div",{children:[R("b",{children:"Longest safe stop"}),pi(a?.max_stop_time_s,2)," s at ",pi(a?.at_time_s,2)," s (",pi(a?.max_stop_distance_m,2)," m farthest)"]}),R("div",{children:[R("b",{children:"Peak rider G"}),o?.peak_g?["x","y","z"].map(l=>`${l} ${pi(o.peak_g[l][0],2)}…${pi(o.peak_g[l][1],2)}`).join(" · "):"—"]}),R("div",{children:[R("b",{children:"MSDV [m/s^1.5]"}),o?.msdv_m_s15?["x","y","z"].map(l=>`${l} ${pi(o.msdv_m_s15[l],2)}`).join(" · "):"—"]}),t&&R("div",{children:[R("b",{children:"Track"}),(t.bytes/1e6).toFixed(1)," MB · loaded in ",(t.timings.ready_ms/1e3).toFixed(2)," s"]})]}),r.segments&&R("table",{class:"segs","aria-label":"Segments",children:[R("thead",{children:R("tr",{children:[R("th",{children:"segment"}),R("th",{children:"kind"}),R("th",{children:"keyframes"}),R("th",{children:"start s"}),R("th",{children:"duration s"}),R("th",{children:"timing"}),R("th",{children:"ratio to optimum"}),R("th",{children:"stretch"})]})}),R("tbody",{children:r.segments.map(l=>R("tr",{children:[R("td",{children:l.segment}),R("td",{children:l.kind}),R("td",{children:l.keyframes.join(", ")}),R("td",{children:pi(l.start_s,3)}),R("td",{children:pi(l.duration_s,3)}),R("td",{children:l.timing}),R("td",{children:l.ratio_to_optimal?l.ratio_to_optimal.toFixed(3):"—"}),R("td",{children:l.stretch_factor&&l.stretch_factor!==1?`×${l.stretch_factor.toFixed(3)}`:""})]},l.segment))})]})]}),(e.phase==="failed"||e.phase==="error")&&R("div",{class:"banner error",role:"alert","data-testid":"compile-error",style:{marginTop:"8px",flexDirection:"column",alignItems:"stretch"},children:[R("div",{children:e.message}),e.report&&R("div",{class:"row",children:[typeof e.report.keyframe=="number"&&R("button",{class:"small",onClick:()=>i.select(e.report.keyframe),children:["Show keyframe ",e.report.keyframe]}),typeof e.report.segment=="number"&&R("span",{children:["segment ",e.report.segment]}),e.report.constraint&&R("span",{children:["· ",e.report.constraint,e.report.cable?` (cable ${e.report.cable})`:""]}),typeof e.report.value=="number"&&R("span",{children:["· ",pi(e.report.value)," vs limit ",pi(e.report.limit)]}),typeof e.report.time_s=="number"&&R("span",{children:["· at ",pi(e.report.time_s)," s"]}),typeof e.report.min_feasible_duration_s=="number"&&R("span",{children:["· minimum feasible duration ",R("b",{children:[pi(e.report.min_feasible_duration_s)," s"]})]}),R("span",{class:"spacer"}),e.fixes.map(l=>R("button",{class:"primary small",title:l.title,onClick:()=>i.applyFix(l),children:l.label},l.label))]}),e.report&&R("details",{children:[R("summary",{children:"Report"}),R("pre",{class:"report",children:JSON.stringify(e.report,null,1)})]})]})]})}function Zo(i){const[,e]=vt(0);return un(()=>{if(i)return i.subscribe(()=>e(t=>t+1))},[i]),i?.version??0}function Bv(i,e,t="application/octet-stream"){const n=URL.createObjectURL(new Blob([e],{type:t})),r=document.createElement("a");r.href=n,r.download=i,document.body.appendChild(r),r.click(),r.remove(),setTimeout(()=>URL.revokeObjectURL(n),1e3)}function ch(i){return new Promise(e=>{const t=document.createElement("input");t.type="file",t.accept=i,t.style.display="none",t.onchange=async()=>{const n=t.files?.[0];t.remove(),e(n?{name:n.name,text:await n.text()}:null)},document.body.appendChild(t),t.click()})}const Uo=["x","y","z","α","β","γ"];function Fr(i){return i==null||Number.isNaN(i)?"":String(i)}function Na(i){return en(i)?{kind:"motion",duration:Fr(i.duration),amplitude:i.amplitude.map(Fr),omega:i.omega_rad_s.map(Fr),phase:(i.phase_deg??[0,0,0,0,0,0]).map(Fr),ramp:i.ramp===void 0?"":Fr(i.ramp),label:i.label??""}:{kind:"pose",pose:i.pose.map(Fr),t:i.t===void 0||i.t===null?"":Fr(i.t),hold:i.hold?Fr(i.hold):"",stop:!!i.stop,interpolation:i.interpolation??"spline",label:i.label??""}}const rp=i=>{const e=i.trim();if(e==="")return null;const t=Number(e);return Number.isFinite(t)?t:NaN};function zv(i,e,t){const n=[],r=(d,f)=>`keyframes[${e}].${d}${f===void 0?"":`[${f}]`}`,s=(d,f,p)=>{const _=rp(d);return _===null?(n.push({loc:r(f,p),msg:"is required"}),0):Number.isNaN(_)?(n.push({loc:r(f,p),msg:`"${d}" is not a number`}),0):_},o=(d,f)=>{const p=rp(d);if(p!==null){if(Number.isNaN(p)){n.push({loc:r(f),msg:`"${d}" is not a number`});return}return p}};if(i.kind==="motion"){const d=t&&en(t)?{...t}:{},f={...d,motion:"sine",duration:s(i.duration,"duration"),amplitude:i.amplitude.map((b,g)=>s(b,"amplitude",g)),omega_rad_s:i.omega.map((b,g)=>s(b,"omega_rad_s",g))},p=i.phase.map((b,g)=>s(b,"phase_deg",g));p.some(b=>b!==0)||d.phase_deg!==void 0?f.phase_deg=p:delete f.phase_deg;const _=o(i.ramp,"ramp");return _===void 0?delete f.ramp:f.ramp=_,i.label?f.label=i.label:delete f.label,{item:f,errors:n}}const c={...t&&!en(t)?{...t}:{},pose:i.pose.map((d,f)=>s(d,"pose",f))},l=o(i.t,"t");l===void 0?delete c.t:c.t=l;const h=o(i.hold,"hold");return h===void 0||h===0?delete c.hold:c.hold=h,i.stop?c.stop=!0:delete c.stop,i.interpolation==="ptp"?c.interpolation="ptp":delete c.interpolation,i.label?c.label=i.label:delete c.label,{item:c,errors:n}}function iu(i,e,t){const n=i,r={omega_rad_s:"omega",phase_deg:"phase"}[e]??e,s=n[r];return Array.isArray(s)?s[t??0]:s}function Hv(i,e,t,n){const r=structuredClone(i),s={omega_rad_s:"omega",phase_deg:"phase"}[e]??e;return Array.isArray(r[s])?r[s][t??0]=n:r[s]=n,r}const ru=(i,e,t)=>{const n=Ko(i.loc);return n.field===e&&(n.sub===null||n.sub===t)};function Gv({store:i,feas:e,margin:t}){const[n,r]=vt({}),[s,o]=vt({}),a=i.doc,c=a.keyframes,l=a.rig??"williams2007",h=(S,M,E,C)=>{const A=`${S}:${M}:${E??""}`,m=c[S],T=Hv(Na(m),M,E,C),{item:O,errors:D}=zv(T,S,m),F=D.find(V=>ru(V,M,E));if(F){r(V=>({...V,[A]:{text:C,base:iu(Na(m),M,E)}})),o(V=>({...V,[A]:F}));return}o(V=>{const J={...V};return delete J[A],J}),r(V=>({...V,[A]:{text:C,base:iu(Na(O),M,E)}})),i.edit(V=>{V.keyframes[S]=O},`cell:${A}`)},d=(S,M,E)=>{const C=`${S}:${M}:${E??""}`;r(A=>{const m={...A};return delete m[C],m}),o(A=>{const m={...A};return delete m[C],m}),i.history.seal()},f=(S,M,E,C,A,m="",T="")=>{const O=`${S}:${E}:${C??""}`,D=iu(M,E,C),F=n[O],V=F&&F.base===D?F.text:D,J=A.some(q=>ru(q,E,C))||!!s[O],k=`keyframes[${S}].${E}${C===null?"":`[${C}]`}`;return R("td",{children:R("input",{type:"text",inputMode:"decimal","aria-label":k,"data-loc":k,value:V,placeholder:m,title:T||k,class:J?"invalid":"",onInput:q=>h(S,E,C,q.target.value),onBlur:()=>d(S,E,C),onFocus:()=>i.select(S)})})},p=(S,M)=>{i.edit(E=>{const C=S===null?E.keyframes.length-1:S,A=Gl(E.keyframes,C),m=M?oi(M):{pose:[A[0]+.1,A[1],A[2],A[3],A[4],A[5]].map(T=>Math.round(T*1e4)/1e4)};E.keyframes.splice(C+1,0,m)}),i.select(S===null?i.doc.keyframes.length-1:S+1)},_=(S,M)=>{const E=S+M;E<0||E>=c.length||(i.edit(C=>{const[A]=C.keyframes.splice(S,1);C.keyframes.splice(E,0,A)}),i.select(E))},b=S=>{c.length<=1||(i.edit(M=>{M.keyframes.splice(S,1)}),i.select(Math.min(S,i.doc.keyframes.length-1)))},g=i.selected,v=[];return c.forEach((S,M)=>{const E=Na(S),C=i.errorsAt(M),m=[...Object.entries(s).filter(([D])=>D.startsWith(`${M}:`)).map(([,D])=>D),...C],T=`${g===M?"sel":""}`,O=R("td",{class:"row",style:{flexWrap:"nowrap",gap:"2px"},children:[R("button",{class:"small",title:"Move up (Alt+↑)","aria-label":`move keyframe ${M} up`,onClick:D=>{D.stopPropagation(),_(M,-1)},disabled:M===0,children:"↑"}),R("button",{class:"small",title:"Move down (Alt+↓)","aria-label":`move keyframe ${M} down`,onClick:D=>{D.stopPropagation(),_(M,1)},disabled:M===c.length-1,children:"↓"}),R("button",{class:"small",title:"Duplicate below","aria-label":`duplicate keyframe ${M}`,onClick:D=>{D.stopPropagation(),p(M,S)},children:"+"}),R("button",{class:"small danger",title:"Delete (Del)","aria-label":`delete keyframe ${M}`,onClick:D=>{D.stopPropagation(),b(M)},disabled:c.length<=1,children:"×"})]});if(en(S)){const D=E;v.push(R("tr",{class:`${T} sub`,"data-index":M,onClick:()=>i.select(M),children:[R("td",{class:"idx",title:"canned motion: sines about the pose where it starts",children:[R("span",{class:"kind",children:"SINE"})," ",M]}),Uo.map((F,V)=>f(M,D,"amplitude",V,m,"0",`amplitude ${F} (${V<3?"m":"deg"})`)),f(M,D,"duration",null,m,"s","duration [s]"),f(M,D,"ramp",null,m,"1","fade-in and fade-out [s]"),R("td",{colSpan:2,class:"muted",style:{fontSize:"11px"},children:"amp · dur · ramp"}),O]},`m${M}`),R("tr",{class:`${T} sub`,"data-index":M,onClick:()=>i.select(M),children:[R("td",{class:"idx muted",children:"ω"}),Uo.map((F,V)=>f(M,D,"omega_rad_s",V,m,"0",`angular frequency ${F} [rad/s]`)),R("td",{colSpan:5,class:"muted",style:{fontSize:"11px",textAlign:"left"},children:"rad/s"})]},`mw${M}`),R("tr",{class:T,"data-index":M,onClick:()=>i.select(M),children:[R("td",{class:"idx muted",children:"φ"}),Uo.map((F,V)=>f(M,D,"phase_deg",V,m,"0",`phase ${F} [deg]`)),R("td",{colSpan:5,class:"muted",style:{fontSize:"11px",textAlign:"left"},children:"deg"})]},`mp${M}`))}else{const D=E,F=e.get(l,S.pose,t),V=F==="pending"||!F?"dot":F.feasible?"dot ok":"dot bad",J=F==="pending"||!F?"checking the static tension margin…":F.feasible?`statically feasible: margin ${F.margin.toFixed(0)} N`:`outside the feasible workspace: margin ${Number.isFinite(F.margin)?F.margin.toFixed(0):"?"} N (needs ${t} N)`;v.push(R("tr",{class:T,"data-index":M,onClick:()=>i.select(M),children:[R("td",{class:"idx",children:[R("span",{class:V,title:J,"data-feasible":F==="pending"||!F?"":String(F.feasible)})," ",M]}),Uo.map((k,q)=>f(M,D,"pose",q,m,"",`${k} [${q<3?"m":"deg"}]`)),f(M,D,"t",null,m,"—","absolute ride time wanted here [s] (empty: planned)"),f(M,D,"hold",null,m,"0","seconds at rest here"),R("td",{children:R("input",{type:"checkbox","aria-label":`keyframes[${M}].stop`,checked:D.stop,title:"come to rest here",onChange:k=>i.edit(q=>{const re=q.keyframes[M];k.target.checked?re.stop=!0:delete re.stop})})}),R("td",{children:R("select",{"aria-label":`keyframes[${M}].interpolation`,value:D.interpolation,class:m.some(k=>ru(k,"interpolation",null))?"invalid":"",onChange:k=>i.edit(q=>{const re=q.keyframes[M];k.target.value==="ptp"?re.interpolation="ptp":delete re.interpolation}),children:[R("option",{value:"spline",children:"spline"}),R("option",{value:"ptp",children:"ptp"})]})}),O]},`k${M}`))}for(const D of m)v.push(R("tr",{class:"err-line","data-error-index":M,children:R("td",{colSpan:13,role:"alert",children:[D.loc,": ",D.msg]})},`e${M}:${D.loc}:${D.msg}`))}),R("div",{class:"col",style:{display:"flex",flexDirection:"column",minHeight:0,flex:1},children:[R("div",{class:"row",style:{marginBottom:"6px"},children:[R("button",{class:"small",onClick:()=>p(g),title:"New keyframe after the selected one (N)",children:"+ Keyframe"}),R("select",{class:"small","aria-label":"Insert a canned motion",value:"",onChange:S=>{const M=Dd.find(E=>E.name===S.target.value);M&&p(g,M.motion)},children:[R("option",{value:"",children:"+ Canned motion…"}),Dd.map(S=>R("option",{value:S.name,children:S.name},S.name))]}),R("span",{class:"spacer"}),R("span",{class:"muted",children:[c.length," item",c.length===1?"":"s"," · pose x y z [m], α β γ [deg] (Z-Y-X)"]})]}),R("div",{class:"scroll",children:R("table",{class:"kf","aria-label":"Keyframes",children:[R("thead",{children:R("tr",{children:[R("th",{children:"#"}),Uo.map((S,M)=>R("th",{children:[S," ",M<3?"m":"°"]},S)),R("th",{children:"t s"}),R("th",{children:"hold s"}),R("th",{children:"stop"}),R("th",{children:"interp."}),R("th",{})]})}),R("tbody",{children:v})]})})]})}const Vv=!0,Cn="u-",Wv="uplot",Xv=Cn+"hz",qv=Cn+"vt",Yv=Cn+"title",$v=Cn+"wrap",Kv=Cn+"under",Zv=Cn+"over",jv=Cn+"axis",ms=Cn+"off",Jv=Cn+"select",Qv=Cn+"cursor-x",ex=Cn+"cursor-y",tx=Cn+"cursor-pt",nx=Cn+"legend",ix=Cn+"live",rx=Cn+"inline",sx=Cn+"series",ox=Cn+"marker",sp=Cn+"label",ax=Cn+"value",jo="width",Jo="height",Fo="top",op="bottom",Os="left",su="right",vf="#000",ap=vf+"0",ou="mousemove",lp="mousedown",au="mouseup",cp="mouseenter",up="mouseleave",hp="dblclick",lx="resize",cx="scroll",fp="change",Xl="dppxchange",xf="--",Mo=typeof window<"u",uh=Mo?document:null,lo=Mo?window:null,ux=Mo?navigator:null;let Pt,Ua;function hh(){let i=devicePixelRatio;Pt!=i&&(Pt=i,Ua&&dh(fp,Ua,hh),Ua=matchMedia(`(min-resolution: ${Pt-.001}dppx) and (max-resolution: ${Pt+.001}dppx)`),_s(fp,Ua,hh),lo.dispatchEvent(new CustomEvent(Xl)))}function _i(i,e){if(e!=null){let t=i.classList;!t.contains(e)&&t.add(e)}}function fh(i,e){let t=i.classList;t.contains(e)&&t.remove(e)}function jt(i,e,t){i.style[e]=t+"px"}function Fi(i,e,t,n){let r=uh.createElement(i);return e!=null&&_i(r,e),t?.insertBefore(r,n),r}function Ei(i,e){return Fi("div",i,e)}const dp=new WeakMap;function Ki(i,e,t,n,r){let s="translate("+e+"px,"+t+"px)",o=dp.get(i);s!=o&&(i.style.transform=s,dp.set(i,s),e<0||t<0||e>n||t>r?_i(i,ms):fh(i,ms))}const pp=new WeakMap;function mp(i,e,t){let n=e+t,r=pp.get(i);n!=r&&(pp.set(i,n),i.style.background=e,i.style.borderColor=t)}const gp=new WeakMap;function _p(i,e,t,n){let r=e+""+t,s=gp.get(i);r!=s&&(gp.set(i,r),i.style.height=t+"px",i.style.width=e+"px",i.style.marginLeft=n?-e/2+"px":0,i.style.marginTop=n?-t/2+"px":0)}const yf={passive:!0},hx={...yf,capture:!0};function _s(i,e,t,n){e.addEventListener(i,t,n?hx:yf)}function dh(i,e,t,n){e.removeEventListener(i,t,yf)}Mo&&hh();function Oi(i,e,t,n){let r;t=t||0,n=n||e.length-1;let s=n<=2147483647;for(;n-t>1;)r=s?t+n>>1:xi((t+n)/2),e[r]<i?t=r:n=r;return i-e[t]<=e[n]-i?t:n}function e_(i){return(t,n,r)=>{let s=-1,o=-1;for(let a=n;a<=r;a++)if(i(t[a])){s=a;break}for(let a=r;a>=n;a--)if(i(t[a])){o=a;break}return[s,o]}}const t_=i=>i!=null,n_=i=>i!=null&&i>0,lc=e_(t_),fx=e_(n_);function dx(i,e,t,n=0,r=!1){let s=r?fx:lc,o=r?n_:t_;[e,t]=s(i,e,t);let a=i[e],c=i[e];if(e>-1)if(n==1)a=i[e],c=i[t];else if(n==-1)a=i[t],c=i[e];else for(let l=e;l<=t;l++){let h=i[l];o(h)&&(h<a?a=h:h>c&&(c=h))}return[a??Ht,c??-Ht]}function cc(i,e,t,n){let r=yp(i),s=yp(e);i==e&&(r==-1?(i*=t,e/=t):(i/=t,e*=t));let o=t==10?br:i_,a=r==1?xi:wi,c=s==1?wi:xi,l=a(o(Tn(i))),h=c(o(Tn(e))),d=po(t,l),f=po(t,h);return t==10&&(l<0&&(d=Gt(d,-l)),h<0&&(f=Gt(f,-h))),n||t==2?(i=d*r,e=f*s):(i=a_(i,d),e=uc(e,f)),[i,e]}function Sf(i,e,t,n){let r=cc(i,e,t,n);return i==0&&(r[0]=0),e==0&&(r[1]=0),r}const Mf=.1,vp={mode:3,pad:Mf},oa={pad:0,soft:null,mode:0},px={min:oa,max:oa};function ql(i,e,t,n){return hc(t)?xp(i,e,t):(oa.pad=t,oa.soft=n?0:null,oa.mode=n?3:0,xp(i,e,px))}function Tt(i,e){return i??e}function mx(i,e,t){for(e=Tt(e,0),t=Tt(t,i.length-1);e<=t;){if(i[e]!=null)return!0;e++}return!1}function xp(i,e,t){let n=t.min,r=t.max,s=Tt(n.pad,0),o=Tt(r.pad,0),a=Tt(n.hard,-Ht),c=Tt(r.hard,Ht),l=Tt(n.soft,Ht),h=Tt(r.soft,-Ht),d=Tt(n.mode,0),f=Tt(r.mode,0),p=e-i,_=br(p),b=ti(Tn(i),Tn(e)),g=br(b),v=Tn(g-_);(p<1e-24||v>10)&&(p=0,(i==0||e==0)&&(p=1e-24,d==2&&l!=Ht&&(s=0),f==2&&h!=-Ht&&(o=0)));let S=p||b||1e3,M=br(S),E=po(10,xi(M)),C=S*(p==0?i==0?.1:1:s),A=Gt(a_(i-C,E/10),24),m=i>=l&&(d==1||d==3&&A<=l||d==2&&A>=l)?l:Ht,T=ti(a,A<m&&i>=m?m:Bi(m,A)),O=S*(p==0?e==0?.1:1:o),D=Gt(uc(e+O,E/10),24),F=e<=h&&(f==1||f==3&&D>=h||f==2&&D<=h)?h:-Ht,V=Bi(c,D>F&&e<=F?F:ti(F,D));return T==V&&T==0&&(V=100),[T,V]}const gx=new Intl.NumberFormat(Mo?ux.language:"en-US"),bf=i=>gx.format(i),yi=Math,Al=yi.PI,Tn=yi.abs,xi=yi.floor,wn=yi.round,wi=yi.ceil,Bi=yi.min,ti=yi.max,po=yi.pow,yp=yi.sign,br=yi.log10,i_=yi.log2,_x=(i,e=1)=>yi.sinh(i)*e,lu=(i,e=1)=>yi.asinh(i/e),Ht=1/0;function Sp(i){return(br((i^i>>31)-(i>>31))|0)+1}function ph(i,e,t){return Bi(ti(i,e),t)}function r_(i){return typeof i=="function"}function _t(i){return r_(i)?i:()=>i}const vx=()=>{},s_=i=>i,o_=(i,e)=>e,xx=i=>null,Mp=i=>!0,bp=(i,e)=>i==e,yx=/\.\d*?(?=9{6,}|0{6,})/gm,ys=i=>{if(c_(i)||jr.has(i))return i;const e=`${i}`,t=e.match(yx);if(t==null)return i;let n=t[0].length-1;if(e.indexOf("e-")!=-1){let[r,s]=e.split("e");return+`${ys(r)}e${s}`}return Gt(i,n)};function fs(i,e){return ys(Gt(ys(i/e))*e)}function uc(i,e){return ys(wi(ys(i/e))*e)}function a_(i,e){return ys(xi(ys(i/e))*e)}function Gt(i,e=0){if(c_(i))return i;let t=10**e,n=i*t*(1+Number.EPSILON);return wn(n)/t}const jr=new Map;function l_(i){return((""+i).split(".")[1]||"").length}function fa(i,e,t,n){let r=[],s=n.map(l_);for(let o=e;o<t;o++){let a=Tn(o),c=Gt(po(i,o),a);for(let l=0;l<n.length;l++){let h=i==10?+`${n[l]}e${o}`:n[l]*c,d=(o>=0?0:a)+(o>=s[l]?0:s[l]),f=i==10?h:Gt(h,d);r.push(f),jr.set(f,d)}}return r}const aa={},Ef=[],mo=[null,null],Wr=Array.isArray,c_=Number.isInteger,Sx=i=>i===void 0;function Ep(i){return typeof i=="string"}function hc(i){let e=!1;if(i!=null){let t=i.constructor;e=t==null||t==Object}return e}function Mx(i){return i!=null&&typeof i=="object"}const bx=Object.getPrototypeOf(Uint8Array),u_="__proto__";function go(i,e=hc){let t;if(Wr(i)){let n=i.find(r=>r!=null);if(Wr(n)||e(n)){t=Array(i.length);for(let r=0;r<i.length;r++)t[r]=go(i[r],e)}else t=i.slice()}else if(i instanceof bx)t=i.slice();else if(e(i)){t={};for(let n in i)n!=u_&&(t[n]=go(i[n],e))}else t=i;return t}function Mn(i){let e=arguments;for(let t=1;t<e.length;t++){let n=e[t];for(let r in n)r!=u_&&(hc(i[r])?Mn(i[r],go(n[r])):i[r]=go(n[r]))}return i}const Ex=0,wx=1,Tx=2;function Ax(i,e,t){for(let n=0,r,s=-1;n<e.length;n++){let o=e[n];if(o>s){for(r=o-1;r>=0&&i[r]==null;)i[r--]=null;for(r=o+1;r<t&&i[r]==null;)i[s=r++]=null}}}function Rx(i,e){if(Lx(i)){let o=i[0].slice();for(let a=1;a<i.length;a++)o.push(...i[a].slice(1));return Dx(o[0])||(o=Px(o)),o}let t=new Set;for(let o=0;o<i.length;o++){let c=i[o][0],l=c.length;for(let h=0;h<l;h++)t.add(c[h])}let n=[Array.from(t).sort((o,a)=>o-a)],r=n[0].length,s=new Map;for(let o=0;o<r;o++)s.set(n[0][o],o);for(let o=0;o<i.length;o++){let a=i[o],c=a[0];for(let l=1;l<a.length;l++){let h=a[l],d=Array(r).fill(void 0),f=e?e[o][l]:wx,p=[];for(let _=0;_<h.length;_++){let b=h[_],g=s.get(c[_]);b===null?f!=Ex&&(d[g]=b,f==Tx&&p.push(g)):d[g]=b}Ax(d,p,r),n.push(d)}}return n}const Cx=typeof queueMicrotask>"u"?i=>Promise.resolve().then(i):queueMicrotask;function Px(i){let e=i[0],t=e.length,n=Array(t);for(let s=0;s<n.length;s++)n[s]=s;n.sort((s,o)=>e[s]-e[o]);let r=[];for(let s=0;s<i.length;s++){let o=i[s],a=Array(t);for(let c=0;c<t;c++)a[c]=o[n[c]];r.push(a)}return r}function Lx(i){let e=i[0][0],t=e.length;for(let n=1;n<i.length;n++){let r=i[n][0];if(r.length!=t)return!1;if(r!=e){for(let s=0;s<t;s++)if(r[s]!=e[s])return!1}}return!0}function Dx(i,e=100){const t=i.length;if(t<=1)return!0;let n=0,r=t-1;for(;n<=r&&i[n]==null;)n++;for(;r>=n&&i[r]==null;)r--;if(r<=n)return!0;const s=ti(1,xi((r-n+1)/e));for(let o=i[n],a=n+s;a<=r;a+=s){const c=i[a];if(c!=null){if(c<=o)return!1;o=c}}return!0}const h_=["January","February","March","April","May","June","July","August","September","October","November","December"],f_=["Sunday","Monday","Tuesday","Wednesday","Thursday","Friday","Saturday"];function d_(i){return i.slice(0,3)}const Ix=f_.map(d_),Nx=h_.map(d_),Ux={MMMM:h_,MMM:Nx,WWWW:f_,WWW:Ix};function Oo(i){return(i<10?"0":"")+i}function Fx(i){return(i<10?"00":i<100?"0":"")+i}const Ox={YYYY:i=>i.getFullYear(),YY:i=>(i.getFullYear()+"").slice(2),MMMM:(i,e)=>e.MMMM[i.getMonth()],MMM:(i,e)=>e.MMM[i.getMonth()],MM:i=>Oo(i.getMonth()+1),M:i=>i.getMonth()+1,DD:i=>Oo(i.getDate()),D:i=>i.getDate(),WWWW:(i,e)=>e.WWWW[i.getDay()],WWW:(i,e)=>e.WWW[i.getDay()],HH:i=>Oo(i.getHours()),H:i=>i.getHours(),h:i=>{let e=i.getHours();return e==0?12:e>12?e-12:e},AA:i=>i.getHours()>=12?"PM":"AM",aa:i=>i.getHours()>=12?"pm":"am",a:i=>i.getHours()>=12?"p":"a",mm:i=>Oo(i.getMinutes()),m:i=>i.getMinutes(),ss:i=>Oo(i.getSeconds()),s:i=>i.getSeconds(),fff:i=>Fx(i.getMilliseconds())};function wf(i,e){e=e||Ux;let t=[],n=/\{([a-z]+)\}|[^{]+/gi,r;for(;r=n.exec(i);)t.push(r[0][0]=="{"?Ox[r[1]]:r[0]);return s=>{let o="";for(let a=0;a<t.length;a++)o+=typeof t[a]=="string"?t[a]:t[a](s,e);return o}}const kx=new Intl.DateTimeFormat().resolvedOptions().timeZone;function Bx(i,e){let t;return e=="UTC"||e=="Etc/UTC"?t=new Date(+i+i.getTimezoneOffset()*6e4):e==kx?t=i:(t=new Date(i.toLocaleString("en-US",{timeZone:e})),t.setMilliseconds(i.getMilliseconds())),t}const p_=i=>i%1==0,Yl=[1,2,2.5,5],zx=fa(10,-32,0,Yl),m_=fa(10,0,32,Yl),Hx=m_.filter(p_),ds=zx.concat(m_),Tf=`
`,g_="{YYYY}",wp=Tf+g_,__="{M}/{D}",Qo=Tf+__,Fa=Qo+"/{YY}",v_="{aa}",Gx="{h}:{mm}",to=Gx+v_,Tp=Tf+to,Ap=":{ss}",Dt=null;function x_(i){let e=i*1e3,t=e*60,n=t*60,r=n*24,s=r*30,o=r*365,c=(i==1?fa(10,0,3,Yl).filter(p_):fa(10,-3,0,Yl)).concat([e,e*5,e*10,e*15,e*30,t,t*5,t*10,t*15,t*30,n,n*2,n*3,n*4,n*6,n*8,n*12,r,r*2,r*3,r*4,r*5,r*6,r*7,r*8,r*9,r*10,r*15,s,s*2,s*3,s*4,s*6,o,o*2,o*5,o*10,o*25,o*50,o*100]);const l=[[o,g_,Dt,Dt,Dt,Dt,Dt,Dt,1],[r*28,"{MMM}",wp,Dt,Dt,Dt,Dt,Dt,1],[r,__,wp,Dt,Dt,Dt,Dt,Dt,1],[n,"{h}"+v_,Fa,Dt,Qo,Dt,Dt,Dt,1],[t,to,Fa,Dt,Qo,Dt,Dt,Dt,1],[e,Ap,Fa+" "+to,Dt,Qo+" "+to,Dt,Tp,Dt,1],[i,Ap+".{fff}",Fa+" "+to,Dt,Qo+" "+to,Dt,Tp,Dt,1]];function h(d){return(f,p,_,b,g,v)=>{let S=[],M=g>=o,E=g>=s&&g<o,C=d(_),A=Gt(C*i,3),m=cu(C.getFullYear(),M?0:C.getMonth(),E||M?1:C.getDate()),T=Gt(m*i,3);if(E||M){let O=E?g/s:0,D=M?g/o:0,F=A==T?A:Gt(cu(m.getFullYear()+D,m.getMonth()+O,1)*i,3),V=new Date(wn(F/i)),J=V.getFullYear(),k=V.getMonth();for(let q=0;F<=b;q++){let re=cu(J+D*q,k+O*q,1),$=re-d(Gt(re*i,3));F=Gt((+re+$)*i,3),F<=b&&S.push(F)}}else{let O=g>=r?r:g,D=xi(_)-xi(A),F=T+D+uc(A-T,O);S.push(F);let V=d(F),J=V.getHours()+V.getMinutes()/t+V.getSeconds()/n,k=g/n,q=f.axes[p]._space,re=v/q;for(;F=Gt(F+g,i==1?0:3),!(F>b);)if(k>1){let $=xi(Gt(J+k,6))%24,Z=d(F).getHours()-$;Z>1&&(Z=-1),F-=Z*n,J=(J+k)%24;let ie=S[S.length-1];Gt((F-ie)/g,3)*re>=.7&&S.push(F)}else S.push(F)}return S}}return[c,l,h]}const[Vx,Wx,Xx]=x_(1),[qx,Yx,$x]=x_(.001);fa(2,-53,53,[1]);function Rp(i,e){return i.map(t=>t.map((n,r)=>r==0||r==8||n==null?n:e(r==1||t[8]==0?n:t[1]+n)))}function Cp(i,e){return(t,n,r,s,o)=>{let a=e.find(_=>o>=_[0])||e[e.length-1],c,l,h,d,f,p;return n.map(_=>{let b=i(_),g=b.getFullYear(),v=b.getMonth(),S=b.getDate(),M=b.getHours(),E=b.getMinutes(),C=b.getSeconds(),A=g!=c&&a[2]||v!=l&&a[3]||S!=h&&a[4]||M!=d&&a[5]||E!=f&&a[6]||C!=p&&a[7]||a[1];return c=g,l=v,h=S,d=M,f=E,p=C,A(b)})}}function Kx(i,e){let t=wf(e);return(n,r,s,o,a)=>r.map(c=>t(i(c)))}function cu(i,e,t){return new Date(i,e,t)}function Pp(i,e){return e(i)}const Zx="{YYYY}-{MM}-{DD} {h}:{mm}{aa}";function Lp(i,e){return(t,n,r,s)=>s==null?xf:e(i(n))}function jx(i,e){let t=i.series[e];return t.width?t.stroke(i,e):t.points.width?t.points.stroke(i,e):null}function Jx(i,e){return i.series[e].fill(i,e)}const Qx={show:!0,live:!0,isolate:!1,mount:vx,markers:{show:!0,width:2,stroke:jx,fill:Jx,dash:"solid"},idx:null,idxs:null,values:[]};function ey(i,e){let t=i.cursor.points,n=Ei(),r=t.size(i,e);jt(n,jo,r),jt(n,Jo,r);let s=r/-2;jt(n,"marginLeft",s),jt(n,"marginTop",s);let o=t.width(i,e,r);return o&&jt(n,"borderWidth",o),n}function ty(i,e){let t=i.series[e].points;return t._fill||t._stroke}function ny(i,e){let t=i.series[e].points;return t._stroke||t._fill}function iy(i,e){return i.series[e].points.size}const uu=[0,0];function ry(i,e,t){return uu[0]=e,uu[1]=t,uu}function Oa(i,e,t,n=!0){return r=>{r.button==0&&(!n||r.target==e)&&t(r)}}function hu(i,e,t,n=!0){return r=>{(!n||r.target==e)&&t(r)}}const sy={show:!0,x:!0,y:!0,lock:!1,move:ry,points:{one:!1,show:ey,size:iy,width:0,stroke:ny,fill:ty},bind:{mousedown:Oa,mouseup:Oa,click:Oa,dblclick:Oa,mousemove:hu,mouseleave:hu,mouseenter:hu},drag:{setScale:!0,x:!0,y:!1,dist:0,uni:null,click:(i,e)=>{e.stopPropagation(),e.stopImmediatePropagation()},_x:!1,_y:!1},focus:{dist:(i,e,t,n,r)=>n-r,prox:-1,bias:0},hover:{skip:[void 0],prox:null,bias:0},left:-10,top:-10,idx:null,dataIdx:null,idxs:null,event:null},y_={show:!0,stroke:"rgba(0,0,0,0.07)",width:2},Af=Mn({},y_,{filter:o_}),S_=Mn({},Af,{size:10}),M_=Mn({},y_,{show:!1}),Rf='12px system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, "Noto Sans", sans-serif, "Apple Color Emoji", "Segoe UI Emoji", "Segoe UI Symbol", "Noto Color Emoji"',b_="bold "+Rf,E_=1.5,Dp={show:!0,scale:"x",stroke:vf,space:50,gap:5,alignTo:1,size:50,labelGap:0,labelSize:30,labelFont:b_,side:2,grid:Af,ticks:S_,border:M_,font:Rf,lineGap:E_,rotate:0},oy="Value",ay="Time",Ip={show:!0,scale:"x",auto:!1,sorted:1,min:Ht,max:-Ht,idxs:[]};function ly(i,e,t,n,r){return e.map(s=>s==null?"":bf(s))}function cy(i,e,t,n,r,s,o){let a=[],c=jr.get(r)||0;t=o?t:Gt(uc(t,r),c);for(let l=t;l<=n;l=Gt(l+r,c))a.push(Object.is(l,-0)?0:l);return a}function mh(i,e,t,n,r,s,o){const a=[],c=i.scales[i.axes[e].scale].log,l=c==10?br:i_,h=xi(l(t));r=po(c,h),c==10&&(r=ds[Oi(r,ds)]);let d=t,f=r*c;c==10&&(f=ds[Oi(f,ds)]);do a.push(d),d=d+r,c==10&&!jr.has(d)&&(d=Gt(d,jr.get(r))),d>=f&&(r=d,f=r*c,c==10&&(f=ds[Oi(f,ds)]));while(d<=n);return a}function uy(i,e,t,n,r,s,o){let c=i.scales[i.axes[e].scale].asinh,l=n>c?mh(i,e,ti(c,t),n,r):[c],h=n>=0&&t<=0?[0]:[];return(t<-c?mh(i,e,ti(c,-n),-t,r):[c]).reverse().map(f=>-f).concat(h,l)}const w_=/./,hy=/[12357]/,fy=/[125]/,Np=/1/,gh=(i,e,t,n)=>i.map((r,s)=>e==4&&r==0||s%n==0&&t.test(r.toExponential()[r<0?1:0])?r:null);function dy(i,e,t,n,r){let s=i.axes[t],o=s.scale,a=i.scales[o],c=i.valToPos,l=s._space,h=c(10,o),d=c(9,o)-h>=l?w_:c(7,o)-h>=l?hy:c(5,o)-h>=l?fy:Np;if(d==Np){let f=Tn(c(1,o)-h);if(f<l)return gh(e.slice().reverse(),a.distr,d,wi(l/f)).reverse()}return gh(e,a.distr,d,1)}function py(i,e,t,n,r){let s=i.axes[t],o=s.scale,a=s._space,c=i.valToPos,l=Tn(c(1,o)-c(2,o));return l<a?gh(e.slice().reverse(),3,w_,wi(a/l)).reverse():e}function my(i,e,t,n){return n==null?xf:e==null?"":bf(e)}const Up={show:!0,scale:"y",stroke:vf,space:30,gap:5,alignTo:1,size:50,labelGap:0,labelSize:30,labelFont:b_,side:3,grid:Af,ticks:S_,border:M_,font:Rf,lineGap:E_,rotate:0};function gy(i,e){let t=3+(i||1)*2;return Gt(t*e,3)}function _y(i,e){let{scale:t,idxs:n}=i.series[0],r=i._data[0],s=i.valToPos(r[n[0]],t,!0),o=i.valToPos(r[n[1]],t,!0),a=Tn(o-s),c=i.series[e],l=a/(c.points.space*Pt);return n[1]-n[0]<=l}const Fp={scale:null,auto:!0,sorted:0,min:Ht,max:-Ht},T_=(i,e,t,n,r)=>r,Op={show:!0,auto:!0,sorted:0,gaps:T_,alpha:1,facets:[Mn({},Fp,{scale:"x"}),Mn({},Fp,{scale:"y"})]},kp={scale:"y",auto:!0,sorted:0,show:!0,spanGaps:!1,gaps:T_,alpha:1,points:{show:_y,filter:null},values:null,min:Ht,max:-Ht,idxs:[],path:null,clip:null};function vy(i,e,t,n,r){return t/10}const A_={time:Vv,auto:!0,distr:1,log:10,asinh:1,min:null,max:null,dir:1,ori:0},xy=Mn({},A_,{time:!1,ori:1}),Bp={};function R_(i,e){let t=Bp[i];return t||(t={key:i,plots:[],sub(n){t.plots.push(n)},unsub(n){t.plots=t.plots.filter(r=>r!=n)},pub(n,r,s,o,a,c,l){for(let h=0;h<t.plots.length;h++)t.plots[h]!=r&&t.plots[h].pub(n,r,s,o,a,c,l)}},i!=null&&(Bp[i]=t)),t}const _o=1,_h=2;function bs(i,e,t){const n=i.mode,r=i.series[e],s=n==2?i._data[e]:i._data,o=i.scales,a=i.bbox;let c=s[0],l=n==2?s[1]:s[e],h=n==2?o[r.facets[0].scale]:o[i.series[0].scale],d=n==2?o[r.facets[1].scale]:o[r.scale],f=a.left,p=a.top,_=a.width,b=a.height,g=i.valToPosH,v=i.valToPosV;return h.ori==0?t(r,c,l,h,d,g,v,f,p,_,b,dc,bo,mc,P_,D_):t(r,c,l,h,d,v,g,p,f,b,_,pc,Eo,Lf,L_,I_)}function Cf(i,e){let t=0,n=0,r=Tt(i.bands,Ef);for(let s=0;s<r.length;s++){let o=r[s];o.series[0]==e?t=o.dir:o.series[1]==e&&(o.dir==1?n|=1:n|=2)}return[t,n==1?-1:n==2?1:n==3?2:0]}function yy(i,e,t,n,r){let s=i.mode,o=i.series[e],a=s==2?o.facets[1].scale:o.scale,c=i.scales[a];return r==-1?c.min:r==1?c.max:c.distr==3?c.dir==1?c.min:c.max:0}function Er(i,e,t,n,r,s){return bs(i,e,(o,a,c,l,h,d,f,p,_,b,g)=>{let v=o.pxRound;const S=l.dir*(l.ori==0?1:-1),M=l.ori==0?bo:Eo;let E,C;S==1?(E=t,C=n):(E=n,C=t);let A=v(d(a[E],l,b,p)),m=v(f(c[E],h,g,_)),T=v(d(a[C],l,b,p)),O=v(f(s==1?h.max:h.min,h,g,_)),D=new Path2D(r);return M(D,T,O),M(D,A,O),M(D,A,m),D})}function fc(i,e,t,n,r,s){let o=null;if(i.length>0){o=new Path2D;const a=e==0?mc:Lf;let c=t;for(let d=0;d<i.length;d++){let f=i[d];if(f[1]>f[0]){let p=f[0]-c;p>0&&a(o,c,n,p,n+s),c=f[1]}}let l=t+r-c,h=10;l>0&&a(o,c,n-h/2,l,n+s+h)}return o}function Sy(i,e,t){let n=i[i.length-1];n&&n[0]==e?n[1]=t:i.push([e,t])}function Pf(i,e,t,n,r,s,o){let a=[],c=i.length;for(let l=r==1?t:n;l>=t&&l<=n;l+=r)if(e[l]===null){let d=l,f=l;if(r==1)for(;++l<=n&&e[l]===null;)f=l;else for(;--l>=t&&e[l]===null;)f=l;let p=s(i[d]),_=f==d?p:s(i[f]),b=d-r;p=o<=0&&b>=0&&b<c?s(i[b]):p;let v=f+r;_=o>=0&&v>=0&&v<c?s(i[v]):_,_>=p&&a.push([p,_])}return a}function zp(i){return i==0?s_:i==1?wn:e=>fs(e,i)}function C_(i){let e=i==0?dc:pc,t=i==0?(r,s,o,a,c,l)=>{r.arcTo(s,o,a,c,l)}:(r,s,o,a,c,l)=>{r.arcTo(o,s,c,a,l)},n=i==0?(r,s,o,a,c)=>{r.rect(s,o,a,c)}:(r,s,o,a,c)=>{r.rect(o,s,c,a)};return(r,s,o,a,c,l=0,h=0)=>{l==0&&h==0?n(r,s,o,a,c):(l=Bi(l,a/2,c/2),h=Bi(h,a/2,c/2),e(r,s+l,o),t(r,s+a,o,s+a,o+c,l),t(r,s+a,o+c,s,o+c,h),t(r,s,o+c,s,o,h),t(r,s,o,s+a,o,l),r.closePath())}}const dc=(i,e,t)=>{i.moveTo(e,t)},pc=(i,e,t)=>{i.moveTo(t,e)},bo=(i,e,t)=>{i.lineTo(e,t)},Eo=(i,e,t)=>{i.lineTo(t,e)},mc=C_(0),Lf=C_(1),P_=(i,e,t,n,r,s)=>{i.arc(e,t,n,r,s)},L_=(i,e,t,n,r,s)=>{i.arc(t,e,n,r,s)},D_=(i,e,t,n,r,s,o)=>{i.bezierCurveTo(e,t,n,r,s,o)},I_=(i,e,t,n,r,s,o)=>{i.bezierCurveTo(t,e,r,n,o,s)};function N_(i){return(e,t,n,r,s)=>bs(e,t,(o,a,c,l,h,d,f,p,_,b,g)=>{let{pxRound:v,points:S}=o,M,E;l.ori==0?(M=dc,E=P_):(M=pc,E=L_);const C=Gt(S.width*Pt,3);let A=(S.size-S.width)/2*Pt,m=Gt(A*2,3),T=new Path2D,O=new Path2D,{left:D,top:F,width:V,height:J}=e.bbox;mc(O,D-m,F-m,V+m*2,J+m*2);const k=q=>{if(c[q]!=null){let re=v(d(a[q],l,b,p)),$=v(f(c[q],h,g,_));M(T,re+A,$),E(T,re,$,A,0,Al*2)}};if(s)s.forEach(k);else for(let q=n;q<=r;q++)k(q);return{stroke:C>0?T:null,fill:T,clip:O,flags:_o|_h}})}function U_(i){return(e,t,n,r,s,o)=>{n!=r&&(s!=n&&o!=n&&i(e,t,n),s!=r&&o!=r&&i(e,t,r),i(e,t,o))}}const My=U_(bo),by=U_(Eo);function F_(i){const e=Tt(i?.alignGaps,0);return(t,n,r,s)=>bs(t,n,(o,a,c,l,h,d,f,p,_,b,g)=>{[r,s]=lc(c,r,s);let v=o.pxRound,S=J=>v(d(J,l,b,p)),M=J=>v(f(J,h,g,_)),E,C;l.ori==0?(E=bo,C=My):(E=Eo,C=by);const A=l.dir*(l.ori==0?1:-1),m={stroke:new Path2D,fill:null,clip:null,band:null,gaps:null,flags:_o},T=m.stroke;let O=!1;if(s-r>=b*4){let J=he=>t.posToVal(he,l.key,!0),k=null,q=null,re,$,se,ne=S(a[A==1?r:s]),Z=S(a[r]),ie=S(a[s]),de=J(A==1?Z+1:ie-1);for(let he=A==1?r:s;he>=r&&he<=s;he+=A){let ae=a[he],xe=(A==1?ae<de:ae>de)?ne:S(ae),me=c[he];xe==ne?me!=null?($=me,k==null?(E(T,xe,M($)),re=k=q=$):$<k?k=$:$>q&&(q=$)):me===null&&(O=!0):(k!=null&&C(T,ne,M(k),M(q),M(re),M($)),me!=null?($=me,E(T,xe,M($)),k=q=re=$):(k=q=null,me===null&&(O=!0)),ne=xe,de=J(ne+A))}k!=null&&k!=q&&se!=ne&&C(T,ne,M(k),M(q),M(re),M($))}else for(let J=A==1?r:s;J>=r&&J<=s;J+=A){let k=c[J];k===null?O=!0:k!=null&&E(T,S(a[J]),M(k))}let[F,V]=Cf(t,n);if(o.fill!=null||F!=0){let J=m.fill=new Path2D(T),k=o.fillTo(t,n,o.min,o.max,F),q=M(k),re=S(a[r]),$=S(a[s]);A==-1&&([$,re]=[re,$]),E(J,$,q),E(J,re,q)}if(!o.spanGaps){let J=[];O&&J.push(...Pf(a,c,r,s,A,S,e)),m.gaps=J=o.gaps(t,n,r,s,J),m.clip=fc(J,l.ori,p,_,b,g)}return V!=0&&(m.band=V==2?[Er(t,n,r,s,T,-1),Er(t,n,r,s,T,1)]:Er(t,n,r,s,T,V)),m})}function Ey(i){const e=Tt(i.align,1),t=Tt(i.ascDesc,!1),n=Tt(i.alignGaps,0),r=Tt(i.extend,!1);return(s,o,a,c)=>bs(s,o,(l,h,d,f,p,_,b,g,v,S,M)=>{[a,c]=lc(d,a,c);let E=l.pxRound,{left:C,width:A}=s.bbox,m=Z=>E(_(Z,f,S,g)),T=Z=>E(b(Z,p,M,v)),O=f.ori==0?bo:Eo;const D={stroke:new Path2D,fill:null,clip:null,band:null,gaps:null,flags:_o},F=D.stroke,V=f.dir*(f.ori==0?1:-1);let J=T(d[V==1?a:c]),k=m(h[V==1?a:c]),q=k,re=k;r&&e==-1&&(re=C,O(F,re,J)),O(F,k,J);for(let Z=V==1?a:c;Z>=a&&Z<=c;Z+=V){let ie=d[Z];if(ie==null)continue;let de=m(h[Z]),he=T(ie);e==1?O(F,de,J):O(F,q,he),O(F,de,he),J=he,q=de}let $=q;r&&e==1&&($=C+A,O(F,$,J));let[se,ne]=Cf(s,o);if(l.fill!=null||se!=0){let Z=D.fill=new Path2D(F),ie=l.fillTo(s,o,l.min,l.max,se),de=T(ie);O(Z,$,de),O(Z,re,de)}if(!l.spanGaps){let Z=[];Z.push(...Pf(h,d,a,c,V,m,n));let ie=l.width*Pt/2,de=t||e==1?ie:-ie,he=t||e==-1?-ie:ie;Z.forEach(ae=>{ae[0]+=de,ae[1]+=he}),D.gaps=Z=l.gaps(s,o,a,c,Z),D.clip=fc(Z,f.ori,g,v,S,M)}return ne!=0&&(D.band=ne==2?[Er(s,o,a,c,F,-1),Er(s,o,a,c,F,1)]:Er(s,o,a,c,F,ne)),D})}function Hp(i,e,t,n,r,s,o=Ht){if(i.length>1){let a=null;for(let c=0,l=1/0;c<i.length;c++)if(e[c]!==void 0){if(a!=null){let h=Tn(i[c]-i[a]);h<l&&(l=h,o=Tn(t(i[c],n,r,s)-t(i[a],n,r,s)))}a=c}}return o}function wy(i){i=i||aa;const e=Tt(i.size,[.6,Ht,1]),t=i.align||0,n=i.gap||0;let r=i.radius;r=r==null?[0,0]:typeof r=="number"?[r,0]:r;const s=_t(r),o=1-e[0],a=Tt(e[1],Ht),c=Tt(e[2],1),l=Tt(i.disp,aa),h=Tt(i.each,p=>{}),{fill:d,stroke:f}=l;return(p,_,b,g)=>bs(p,_,(v,S,M,E,C,A,m,T,O,D,F)=>{let V=v.pxRound,J=t,k=n*Pt,q=a*Pt,re=c*Pt,$,se;E.ori==0?[$,se]=s(p,_):[se,$]=s(p,_);const ne=E.dir*(E.ori==0?1:-1);let Z=E.ori==0?mc:Lf,ie=E.ori==0?h:(Ae,Ke,je,we,St,Ne,Ye)=>{h(Ae,Ke,je,St,we,Ye,Ne)},de=Tt(p.bands,Ef).find(Ae=>Ae.series[0]==_),he=de!=null?de.dir:0,ae=v.fillTo(p,_,v.min,v.max,he),_e=V(m(ae,C,F,O)),xe,me,Me,ke=D,et=V(v.width*Pt),Fe=!1,rt=null,Xe=null,Ze=null,At=null;d!=null&&(et==0||f!=null)&&(Fe=!0,rt=d.values(p,_,b,g),Xe=new Map,new Set(rt).forEach(Ae=>{Ae!=null&&Xe.set(Ae,new Path2D)}),et>0&&(Ze=f.values(p,_,b,g),At=new Map,new Set(Ze).forEach(Ae=>{Ae!=null&&At.set(Ae,new Path2D)})));let{x0:Rt,size:It}=l;if(Rt!=null&&It!=null){J=1,S=Rt.values(p,_,b,g),Rt.unit==2&&(S=S.map(je=>p.posToVal(T+je*D,E.key,!0)));let Ae=It.values(p,_,b,g);It.unit==2?me=Ae[0]*D:me=A(Ae[0],E,D,T)-A(0,E,D,T),ke=Hp(S,M,A,E,D,T,ke),Me=ke-me+k}else ke=Hp(S,M,A,E,D,T,ke),Me=ke*o+k,me=ke-Me;Me<1&&(Me=0),et>=me/2&&(et=0),Me<5&&(V=s_);let bt=Me>0,rn=ke-Me-(bt?et:0);me=V(ph(rn,re,q)),xe=(J==0?me/2:J==ne?0:me)-J*ne*((J==0?k/2:0)+(bt?et/2:0));const ft={stroke:null,fill:null,clip:null,band:null,gaps:null,flags:0},Xt=Fe?null:new Path2D;let Bt=null;if(de!=null)Bt=p.data[de.series[1]];else{let{y0:Ae,y1:Ke}=l;Ae!=null&&Ke!=null&&(M=Ke.values(p,_,b,g),Bt=Ae.values(p,_,b,g))}let qt=$*me,W=se*me;for(let Ae=ne==1?b:g;Ae>=b&&Ae<=g;Ae+=ne){let Ke=M[Ae];if(Ke==null)continue;if(Bt!=null){let x=Bt[Ae]??0;if(Ke-x==0)continue;_e=m(x,C,F,O)}let je=E.distr!=2||l!=null?S[Ae]:Ae,we=A(je,E,D,T),St=m(Tt(Ke,ae),C,F,O),Ne=V(we-xe),Ye=V(ti(St,_e)),u=V(Bi(St,_e)),y=Ye-u;if(Ke!=null){let x=Ke<0?W:qt,N=Ke<0?qt:W;Fe?(et>0&&Ze[Ae]!=null&&Z(At.get(Ze[Ae]),Ne,u+xi(et/2),me,ti(0,y-et),x,N),rt[Ae]!=null&&Z(Xe.get(rt[Ae]),Ne,u+xi(et/2),me,ti(0,y-et),x,N)):Z(Xt,Ne,u+xi(et/2),me,ti(0,y-et),x,N),ie(p,_,Ae,Ne-et/2,u,me+et,y)}}return et>0?ft.stroke=Fe?At:Xt:Fe||(ft._fill=v.width==0?v._fill:v._stroke??v._fill,ft.width=0),ft.fill=Fe?Xe:Xt,ft})}function Ty(i,e){const t=Tt(e?.alignGaps,0);return(n,r,s,o)=>bs(n,r,(a,c,l,h,d,f,p,_,b,g,v)=>{[s,o]=lc(l,s,o);let S=a.pxRound,M=$=>S(f($,h,g,_)),E=$=>S(p($,d,v,b)),C,A,m;h.ori==0?(C=dc,m=bo,A=D_):(C=pc,m=Eo,A=I_);const T=h.dir*(h.ori==0?1:-1);let O=M(c[T==1?s:o]),D=O,F=[],V=[];for(let $=T==1?s:o;$>=s&&$<=o;$+=T)if(l[$]!=null){let ne=c[$],Z=M(ne);F.push(D=Z),V.push(E(l[$]))}const J={stroke:i(F,V,C,m,A,S),fill:null,clip:null,band:null,gaps:null,flags:_o},k=J.stroke;let[q,re]=Cf(n,r);if(a.fill!=null||q!=0){let $=J.fill=new Path2D(k),se=a.fillTo(n,r,a.min,a.max,q),ne=E(se);m($,D,ne),m($,O,ne)}if(!a.spanGaps){let $=[];$.push(...Pf(c,l,s,o,T,M,t)),J.gaps=$=a.gaps(n,r,s,o,$),J.clip=fc($,h.ori,_,b,g,v)}return re!=0&&(J.band=re==2?[Er(n,r,s,o,k,-1),Er(n,r,s,o,k,1)]:Er(n,r,s,o,k,re)),J})}function Ay(i){return Ty(Ry,i)}function Ry(i,e,t,n,r,s){const o=i.length;if(o<2)return null;const a=new Path2D;if(t(a,i[0],e[0]),o==2)n(a,i[1],e[1]);else{let c=Array(o),l=Array(o-1),h=Array(o-1),d=Array(o-1);for(let f=0;f<o-1;f++)h[f]=e[f+1]-e[f],d[f]=i[f+1]-i[f],l[f]=h[f]/d[f];c[0]=l[0];for(let f=1;f<o-1;f++)l[f]===0||l[f-1]===0||l[f-1]>0!=l[f]>0?c[f]=0:(c[f]=3*(d[f-1]+d[f])/((2*d[f]+d[f-1])/l[f-1]+(d[f]+2*d[f-1])/l[f]),isFinite(c[f])||(c[f]=0));c[o-1]=l[o-2];for(let f=0;f<o-1;f++)r(a,i[f]+d[f]/3,e[f]+c[f]*d[f]/3,i[f+1]-d[f]/3,e[f+1]-c[f+1]*d[f]/3,i[f+1],e[f+1])}return a}const vh=new Set;function Gp(){for(let i of vh)i.syncRect(!0)}Mo&&(_s(lx,lo,Gp),_s(cx,lo,Gp,!0),_s(Xl,lo,()=>{Yn.pxRatio=Pt}));const Cy=F_(),Py=N_();function Vp(i,e,t,n){return(n?[i[0],i[1]].concat(i.slice(2)):[i[0]].concat(i.slice(1))).map((s,o)=>xh(s,o,e,t))}function Ly(i,e){return i.map((t,n)=>n==0?{}:Mn({},e,t))}function xh(i,e,t,n){return Mn({},e==0?t:n,i)}function O_(i,e,t){return e==null?mo:[e,t]}const Dy=O_;function Iy(i,e,t){return e==null?mo:ql(e,t,Mf,!0)}function k_(i,e,t,n){return e==null?mo:cc(e,t,i.scales[n].log,!1)}const Ny=k_;function B_(i,e,t,n){return e==null?mo:Sf(e,t,i.scales[n].log,!1)}const Uy=B_;function Fy(i,e,t,n,r){let s=ti(Sp(i),Sp(e)),o=e-i,a=Oi(r/n*o,t);do{let c=t[a],l=n*c/o;if(l>=r&&s+(c<5?jr.get(c):0)<=17)return[c,l]}while(++a<t.length);return[0,0]}function Wp(i){let e,t;return i=i.replace(/(\d+)px/,(n,r)=>(e=wn((t=+r)*Pt))+"px"),[i,e,t]}function Oy(i){i.show&&[i.font,i.labelFont].forEach(e=>{let t=Gt(e[2]*Pt,1);e[0]=e[0].replace(/[0-9.]+px/,t+"px"),e[1]=t})}function Yn(i,e,t){const n={mode:Tt(i.mode,1)},r=n.mode;function s(w,P,B,H){let ee=P.valToPct(w);return H+B*(P.dir==-1?1-ee:ee)}function o(w,P,B,H){let ee=P.valToPct(w);return H+B*(P.dir==-1?ee:1-ee)}function a(w,P,B,H){return P.ori==0?s(w,P,B,H):o(w,P,B,H)}n.valToPosH=s,n.valToPosV=o;let c=!1;n.status=0;const l=n.root=Ei(Wv);if(i.id!=null&&(l.id=i.id),_i(l,i.class),i.title){let w=Ei(Yv,l);w.textContent=i.title}const h=Fi("canvas"),d=n.ctx=h.getContext("2d"),f=Ei($v,l);_s("click",f,w=>{w.target===_&&($t!=Ls||Jt!=Ds)&&On.click(n,w)},!0);const p=n.under=Ei(Kv,f);f.appendChild(h);const _=n.over=Ei(Zv,f);i=go(i);const b=+Tt(i.pxAlign,1),g=zp(b);(i.plugins||[]).forEach(w=>{w.opts&&(i=w.opts(n,i)||i)});const v=i.ms||.001,S=n.series=r==1?Vp(i.series||[],Ip,kp,!1):Ly(i.series||[null],Op),M=n.axes=Vp(i.axes||[],Dp,Up,!0),E=n.scales={},C=n.bands=i.bands||[];C.forEach(w=>{w.fill=_t(w.fill||null),w.dir=Tt(w.dir,-1)});const A=r==2?S[1].facets[0].scale:S[0].scale,m={axes:dr,series:pt},T=(i.drawOrder||["axes","series"]).map(w=>m[w]);function O(w){const P=w.distr==3?B=>br(B>0?B:w.clamp(n,B,w.min,w.max,w.key)):w.distr==4?B=>lu(B,w.asinh):w.distr==100?B=>w.fwd(B):B=>B;return B=>{let H=P(B),{_min:ee,_max:ue}=w,ge=ue-ee;return(H-ee)/ge}}function D(w){let P=E[w];if(P==null){let B=(i.scales||aa)[w]||aa;if(B.from!=null){D(B.from);let H=Mn({},E[B.from],B,{key:w});H.valToPct=O(H),E[w]=H}else{P=E[w]=Mn({},w==A?A_:xy,B),P.key=w;let H=P.time,ee=P.range,ue=Wr(ee);if((w!=A||r==2&&!H)&&(ue&&(ee[0]==null||ee[1]==null)&&(ee={min:ee[0]==null?vp:{mode:1,hard:ee[0],soft:ee[0]},max:ee[1]==null?vp:{mode:1,hard:ee[1],soft:ee[1]}},ue=!1),!ue&&hc(ee))){let ge=ee;ee=(be,Te,Oe)=>Te==null?mo:ql(Te,Oe,ge)}P.range=_t(ee||(H?Dy:w==A?P.distr==3?Ny:P.distr==4?Uy:O_:P.distr==3?k_:P.distr==4?B_:Iy)),P.auto=_t(ue?!1:P.auto),P.clamp=_t(P.clamp||vy),P._min=P._max=null,P.valToPct=O(P)}}}D("x"),D("y"),r==1&&S.forEach(w=>{D(w.scale)}),M.forEach(w=>{D(w.scale)});for(let w in i.scales)D(w);const F=E[A],V=F.distr;let J,k;F.ori==0?(_i(l,Xv),J=s,k=o):(_i(l,qv),J=o,k=s);const q={};for(let w in E){let P=E[w];(P.min!=null||P.max!=null)&&(q[w]={min:P.min,max:P.max},P.min=P.max=null)}const re=i.tzDate||(w=>new Date(wn(w/v))),$=i.fmtDate||wf,se=v==1?Xx(re):$x(re),ne=Cp(re,Rp(v==1?Wx:Yx,$)),Z=Lp(re,Pp(Zx,$)),ie=[],de=n.legend=Mn({},Qx,i.legend),he=n.cursor=Mn({},sy,{drag:{y:r==2}},i.cursor),ae=de.show,_e=he.show,xe=de.markers;de.idxs=ie,xe.width=_t(xe.width),xe.dash=_t(xe.dash),xe.stroke=_t(xe.stroke),xe.fill=_t(xe.fill);let me,Me,ke,et=[],Fe=[],rt,Xe=!1,Ze={};if(de.live){const w=S[1]?S[1].values:null;Xe=w!=null,rt=Xe?w(n,1,0):{_:0};for(let P in rt)Ze[P]=xf}if(ae)if(me=Fi("table",nx,l),ke=Fi("tbody",null,me),de.mount(n,me),Xe){Me=Fi("thead",null,me,ke);let w=Fi("tr",null,Me);Fi("th",null,w);for(var At in rt)Fi("th",sp,w).textContent=At}else _i(me,rx),de.live&&_i(me,ix);const Rt={show:!0},It={show:!1};function bt(w,P){if(P==0&&(Xe||!de.live||r==2))return mo;let B=[],H=Fi("tr",sx,ke,ke.childNodes[P]);_i(H,w.class),w.show||_i(H,ms);let ee=Fi("th",null,H);if(xe.show){let be=Ei(ox,ee);if(P>0){let Te=xe.width(n,P);Te&&(be.style.border=Te+"px "+xe.dash(n,P)+" "+xe.stroke(n,P)),be.style.background=xe.fill(n,P)}}let ue=Ei(sp,ee);w.label instanceof HTMLElement?ue.appendChild(w.label):ue.textContent=w.label,P>0&&(xe.show||(ue.style.color=w.width>0?xe.stroke(n,P):xe.fill(n,P)),ft("click",ee,be=>{if(he._lock)return;Ue(be);let Te=S.indexOf(w);if((be.ctrlKey||be.metaKey)!=de.isolate){let Oe=S.some((Be,Ge)=>Ge>0&&Ge!=Te&&Be.show);S.forEach((Be,Ge)=>{Ge>0&&Xi(Ge,Oe?Ge==Te?Rt:It:Rt,!0,xn.setSeries)})}else Xi(Te,{show:!w.show},!0,xn.setSeries)},!1),tt&&ft(cp,ee,be=>{he._lock||(Ue(be),Xi(S.indexOf(w),Ns,!0,xn.setSeries))},!1));for(var ge in rt){let be=Fi("td",ax,H);be.textContent="--",B.push(be)}return[H,B]}const rn=new Map;function ft(w,P,B,H=!0){const ee=rn.get(P)||{},ue=he.bind[w](n,P,B,H);ue&&(_s(w,P,ee[w]=ue),rn.set(P,ee))}function Xt(w,P,B){const H=rn.get(P)||{};for(let ee in H)(w==null||ee==w)&&(dh(ee,P,H[ee]),delete H[ee]);w==null&&rn.delete(P)}let Bt=0,qt=0,W=0,Ae=0,Ke=0,je=0,we=Ke,St=je,Ne=W,Ye=Ae,u=0,y=0,x=0,N=0;n.bbox={};let U=!1,z=!1,K=!1,G=!1,Y=!1,oe=!1;function I(w,P,B){(B||w!=n.width||P!=n.height)&&Q(w,P),ct(!1),K=!0,z=!0,Gn()}function Q(w,P){n.width=Bt=W=w,n.height=qt=Ae=P,Ke=je=0,ve(),Ee();let B=n.bbox;u=B.left=fs(Ke*Pt,.5),y=B.top=fs(je*Pt,.5),x=B.width=fs(W*Pt,.5),N=B.height=fs(Ae*Pt,.5)}const te=3;function ye(){let w=!1,P=0;for(;!w;){P++;let B=Rs(P),H=Wi(P);w=P==te||B&&H,w||(Q(n.width,n.height),z=!0)}}function pe({width:w,height:P}){I(w,P)}n.setSize=pe;function ve(){let w=!1,P=!1,B=!1,H=!1;M.forEach((ee,ue)=>{if(ee.show&&ee._show){let{side:ge,_size:be}=ee,Te=ge%2,Oe=ee.label!=null?ee.labelSize:0,Be=be+Oe;Be>0&&(Te?(W-=Be,ge==3?(Ke+=Be,H=!0):B=!0):(Ae-=Be,ge==0?(je+=Be,w=!0):P=!0))}}),Gi[0]=w,Gi[1]=B,Gi[2]=P,Gi[3]=H,W-=Pi[1]+Pi[3],Ke+=Pi[3],Ae-=Pi[2]+Pi[0],je+=Pi[0]}function Ee(){let w=Ke+W,P=je+Ae,B=Ke,H=je;function ee(ue,ge){switch(ue){case 1:return w+=ge,w-ge;case 2:return P+=ge,P-ge;case 3:return B-=ge,B+ge;case 0:return H-=ge,H+ge}}M.forEach((ue,ge)=>{if(ue.show&&ue._show){let be=ue.side;ue._pos=ee(be,ue._size),ue.label!=null&&(ue._lpos=ee(be,ue.labelSize))}})}if(he.dataIdx==null){let w=he.hover,P=w.skip=new Set(w.skip??[]);P.add(void 0);let B=w.prox=_t(w.prox),H=w.bias??=0;he.dataIdx=(ee,ue,ge,be)=>{if(ue==0)return ge;let Te=ge,Oe=B(ee,ue,ge,be)??Ht,Be=Oe>=0&&Oe<Ht,Ge=F.ori==0?W:Ae,st=he.left,Ct=e[0],Et=e[ue];if(P.has(Et[ge])){Te=null;let mt=null,Je=null,$e;if(H==0||H==-1)for($e=ge;mt==null&&$e-- >0;)P.has(Et[$e])||(mt=$e);if(H==0||H==1)for($e=ge;Je==null&&$e++<Et.length;)P.has(Et[$e])||(Je=$e);if(mt!=null||Je!=null)if(Be){let Zt=mt==null?-1/0:J(Ct[mt],F,Ge,0),an=Je==null?1/0:J(Ct[Je],F,Ge,0),In=st-Zt,kt=an-st;In<=kt?In<=Oe&&(Te=mt):kt<=Oe&&(Te=Je)}else Te=Je==null?mt:mt==null?Je:ge-mt<=Je-ge?mt:Je}else Be&&Tn(st-J(Ct[ge],F,Ge,0))>Oe&&(Te=null);return Te}}const Ue=w=>{he.event=w};he.idxs=ie,he._lock=!1;let Se=he.points;Se.show=_t(Se.show),Se.size=_t(Se.size),Se.stroke=_t(Se.stroke),Se.width=_t(Se.width),Se.fill=_t(Se.fill);const Ve=n.focus=Mn({},i.focus||{alpha:.3},he.focus),tt=Ve.prox>=0,Pe=tt&&Se.one;let lt=[],Yt=[],$n=[];function To(w,P){let B=Se.show(n,P);if(B instanceof HTMLElement)return _i(B,tx),_i(B,w.class),Ki(B,-10,-10,W,Ae),_.insertBefore(B,lt[P]),B}function ws(w,P){if(r==1||P>0){let B=r==1&&E[w.scale].time,H=w.value;w.value=B?Ep(H)?Lp(re,Pp(H,$)):H||Z:H||my,w.label=w.label||(B?ay:oy)}if(Pe||P>0){w.width=w.width==null?1:w.width,w.paths=w.paths||Cy||xx,w.fillTo=_t(w.fillTo||yy),w.pxAlign=+Tt(w.pxAlign,b),w.pxRound=zp(w.pxAlign),w.stroke=_t(w.stroke||null),w.fill=_t(w.fill||null),w._stroke=w._fill=w._paths=w._focus=null;let B=gy(ti(1,w.width),1),H=w.points=Mn({},{size:B,width:ti(1,B*.2),stroke:w.stroke,space:B*2,paths:Py,_stroke:null,_fill:null},w.points);H.show=_t(H.show),H.filter=_t(H.filter),H.fill=_t(H.fill),H.stroke=_t(H.stroke),H.paths=_t(H.paths),H.pxAlign=w.pxAlign}if(ae){let B=bt(w,P);et.splice(P,0,B[0]),Fe.splice(P,0,B[1]),de.values.push(null)}if(_e){ie.splice(P,0,null);let B=null;Pe?P==0&&(B=To(w,P)):P>0&&(B=To(w,P)),lt.splice(P,0,B),Yt.splice(P,0,0),$n.splice(P,0,0)}Dn("addSeries",P)}function yc(w,P){P=P??S.length,w=r==1?xh(w,P,Ip,kp):xh(w,P,{},Op),S.splice(P,0,w),ws(S[P],P)}n.addSeries=yc;function Ea(w){if(S.splice(w,1),ae){de.values.splice(w,1),Fe.splice(w,1);let P=et.splice(w,1)[0];Xt(null,P.firstChild),P.remove()}_e&&(ie.splice(w,1),lt.splice(w,1)[0].remove(),Yt.splice(w,1),$n.splice(w,1)),Dn("delSeries",w)}n.delSeries=Ea;const Gi=[!1,!1,!1,!1];function ur(w,P){if(w._show=w.show,w.show){let B=w.side%2,H=E[w.scale];H==null&&(w.scale=B?S[1].scale:A,H=E[w.scale]);let ee=H.time;w.size=_t(w.size),w.space=_t(w.space),w.rotate=_t(w.rotate),Wr(w.incrs)&&w.incrs.forEach(ge=>{!jr.has(ge)&&jr.set(ge,l_(ge))}),w.incrs=_t(w.incrs||(H.distr==2?Hx:ee?v==1?Vx:qx:ds)),w.splits=_t(w.splits||(ee&&H.distr==1?se:H.distr==3?mh:H.distr==4?uy:cy)),w.stroke=_t(w.stroke),w.grid.stroke=_t(w.grid.stroke),w.ticks.stroke=_t(w.ticks.stroke),w.border.stroke=_t(w.border.stroke);let ue=w.values;w.values=Wr(ue)&&!Wr(ue[0])?_t(ue):ee?Wr(ue)?Cp(re,Rp(ue,$)):Ep(ue)?Kx(re,ue):ue||ne:ue||ly,w.filter=_t(w.filter||(H.distr>=3&&H.log==10?dy:H.distr==3&&H.log==2?py:o_)),w.font=Wp(w.font),w.labelFont=Wp(w.labelFont),w._size=w.size(n,null,P,0),w._space=w._rotate=w._incrs=w._found=w._splits=w._values=null,w._size>0&&(Gi[P]=!0,w._el=Ei(jv,f))}}function hr(w,P,B,H){let[ee,ue,ge,be]=B,Te=P%2,Oe=0;return Te==0&&(be||ue)&&(Oe=P==0&&!ee||P==2&&!ge?wn(Dp.size/3):0),Te==1&&(ee||ge)&&(Oe=P==1&&!ue||P==3&&!be?wn(Up.size/2):0),Oe}const Ao=n.padding=(i.padding||[hr,hr,hr,hr]).map(w=>_t(Tt(w,hr))),Pi=n._padding=Ao.map((w,P)=>w(n,P,Gi,0));let sn,dn=null,pn=null;const Vi=r==1?S[0].idxs:null;let ui=null,Cr=!1;function Ro(w,P){if(e=w??[],n.data=n._data=e,r==2){sn=0;for(let B=1;B<S.length;B++)sn+=e[B][0].length}else{e.length==0&&(n.data=n._data=e=[[]]),ui=e[0],sn=ui.length;let B=e;if(V==2){B=e.slice();let H=B[0]=Array(sn);for(let ee=0;ee<sn;ee++)H[ee]=ee}n._data=e=B}if(ct(!0),Dn("setData"),V==2&&(K=!0),P!==!1){let B=F;B.auto(n,Cr)?Co():Dr(A,B.min,B.max),G=G||he.left>=0,oe=!0,Gn()}}n.setData=Ro;function Co(){Cr=!0;let w,P;r==1&&(sn>0?(dn=Vi[0]=0,pn=Vi[1]=sn-1,w=e[0][dn],P=e[0][pn],V==2?(w=dn,P=pn):w==P&&(V==3?[w,P]=cc(w,w,F.log,!1):V==4?[w,P]=Sf(w,w,F.log,!1):F.time?P=w+wn(86400/v):[w,P]=ql(w,P,Mf,!0))):(dn=Vi[0]=w=null,pn=Vi[1]=P=null)),Dr(A,w,P)}let Ts,Pr,As,L,j,fe,le,ce,Re,Le;function Ce(w,P,B,H,ee,ue){w??=ap,B??=Ef,H??="butt",ee??=ap,ue??="round",w!=Ts&&(d.strokeStyle=Ts=w),ee!=Pr&&(d.fillStyle=Pr=ee),P!=As&&(d.lineWidth=As=P),ue!=j&&(d.lineJoin=j=ue),H!=fe&&(d.lineCap=fe=H),B!=L&&d.setLineDash(L=B)}function Ie(w,P,B,H){P!=Pr&&(d.fillStyle=Pr=P),w!=le&&(d.font=le=w),B!=ce&&(d.textAlign=ce=B),H!=Re&&(d.textBaseline=Re=H)}function qe(w,P,B,H,ee=0){if(H.length>0&&w.auto(n,Cr)&&(P==null||P.min==null)){let ue=Tt(dn,0),ge=Tt(pn,H.length-1),be=B.min==null?dx(H,ue,ge,ee,w.distr==3):[B.min,B.max];w.min=Bi(w.min,B.min=be[0]),w.max=ti(w.max,B.max=be[1])}}const it={min:null,max:null};function dt(){for(let H in E){let ee=E[H];q[H]==null&&(ee.min==null||q[A]!=null&&ee.auto(n,Cr))&&(q[H]=it)}for(let H in E){let ee=E[H];q[H]==null&&ee.from!=null&&q[ee.from]!=null&&(q[H]=it)}q[A]!=null&&ct(!0);let w={};for(let H in q){let ee=q[H];if(ee!=null){let ue=w[H]=go(E[H],Mx);if(ee.min!=null)Mn(ue,ee);else if(H!=A||r==2)if(sn==0&&ue.from==null){let ge=ue.range(n,null,null,H);ue.min=ge[0],ue.max=ge[1]}else ue.min=Ht,ue.max=-Ht}}if(sn>0){S.forEach((H,ee)=>{if(r==1){let ue=H.scale,ge=q[ue];if(ge==null)return;let be=w[ue];if(ee==0){let Te=be.range(n,be.min,be.max,ue);be.min=Te[0],be.max=Te[1],dn=Oi(be.min,e[0]),pn=Oi(be.max,e[0]),pn-dn>1&&(e[0][dn]<be.min&&dn++,e[0][pn]>be.max&&pn--),H.min=ui[dn],H.max=ui[pn]}else H.show&&H.auto&&qe(be,ge,H,e[ee],H.sorted);H.idxs[0]=dn,H.idxs[1]=pn}else if(ee>0&&H.show&&H.auto){let[ue,ge]=H.facets,be=ue.scale,Te=ge.scale,[Oe,Be]=e[ee],Ge=w[be],st=w[Te];Ge!=null&&qe(Ge,q[be],ue,Oe,ue.sorted),st!=null&&qe(st,q[Te],ge,Be,ge.sorted),H.min=ge.min,H.max=ge.max}});for(let H in w){let ee=w[H],ue=q[H];if(ee.from==null&&(ue==null||ue.min==null)){let ge=ee.range(n,ee.min==Ht?null:ee.min,ee.max==-Ht?null:ee.max,H);ee.min=ge[0],ee.max=ge[1]}}}for(let H in w){let ee=w[H];if(ee.from!=null){let ue=w[ee.from];if(ue.min==null)ee.min=ee.max=null;else{let ge=ee.range(n,ue.min,ue.max,H);ee.min=ge[0],ee.max=ge[1]}}}let P={},B=!1;for(let H in w){let ee=w[H],ue=E[H];if(ue.min!=ee.min||ue.max!=ee.max){ue.min=ee.min,ue.max=ee.max;let ge=ue.distr;ue._min=ge==3?br(ue.min):ge==4?lu(ue.min,ue.asinh):ge==100?ue.fwd(ue.min):ue.min,ue._max=ge==3?br(ue.max):ge==4?lu(ue.max,ue.asinh):ge==100?ue.fwd(ue.max):ue.max,P[H]=B=!0}}if(B){S.forEach((H,ee)=>{r==2?ee>0&&P.y&&(H._paths=null):P[H.scale]&&(H._paths=null)});for(let H in P)K=!0,Dn("setScale",H);_e&&he.left>=0&&(G=oe=!0)}for(let H in q)q[H]=null}function We(w){let P=ph(dn-1,0,sn-1),B=ph(pn+1,0,sn-1);for(;w[P]==null&&P>0;)P--;for(;w[B]==null&&B<sn-1;)B++;return[P,B]}function pt(){if(sn>0){let w=S.some(P=>P._focus)&&Le!=Ve.alpha;w&&(d.globalAlpha=Le=Ve.alpha),S.forEach((P,B)=>{if(B>0&&P.show&&(tn(B,!1),tn(B,!0),P._paths==null)){let H=Le;Le!=P.alpha&&(d.globalAlpha=Le=P.alpha);let ee=r==2?[0,e[B][0].length-1]:We(e[B]);P._paths=P.paths(n,B,ee[0],ee[1]),Le!=H&&(d.globalAlpha=Le=H)}}),S.forEach((P,B)=>{if(B>0&&P.show){let H=Le;Le!=P.alpha&&(d.globalAlpha=Le=P.alpha),P._paths!=null&&Nt(B,!1);{let ee=P._paths!=null?P._paths.gaps:null,ue=P.points.show(n,B,dn,pn,ee),ge=P.points.filter(n,B,ue,ee);(ue||ge)&&(P.points._paths=P.points.paths(n,B,dn,pn,ge),Nt(B,!0))}Le!=H&&(d.globalAlpha=Le=H),Dn("drawSeries",B)}}),w&&(d.globalAlpha=Le=1)}}function tn(w,P){let B=P?S[w].points:S[w];B._stroke=B.stroke(n,w),B._fill=B.fill(n,w)}function Nt(w,P){let B=P?S[w].points:S[w],{stroke:H,fill:ee,clip:ue,flags:ge,_stroke:be=B._stroke,_fill:Te=B._fill,_width:Oe=B.width}=B._paths;Oe=Gt(Oe*Pt,3);let Be=null,Ge=Oe%2/2;P&&Te==null&&(Te=Oe>0?"#fff":be);let st=B.pxAlign==1&&Ge>0;if(st&&d.translate(Ge,Ge),!P){let Ct=u-Oe/2,Et=y-Oe/2,mt=x+Oe,Je=N+Oe;Be=new Path2D,Be.rect(Ct,Et,mt,Je)}P?He(be,Oe,B.dash,B.cap,Te,H,ee,ge,ue):Ut(w,be,Oe,B.dash,B.cap,Te,H,ee,ge,Be,ue),st&&d.translate(-Ge,-Ge)}function Ut(w,P,B,H,ee,ue,ge,be,Te,Oe,Be){let Ge=!1;Te!=0&&C.forEach((st,Ct)=>{if(st.series[0]==w){let Et=S[st.series[1]],mt=e[st.series[1]],Je=(Et._paths||aa).band;Wr(Je)&&(Je=st.dir==1?Je[0]:Je[1]);let $e,Zt=null;Et.show&&Je&&mx(mt,dn,pn)?(Zt=st.fill(n,Ct)||ue,$e=Et._paths.clip):Je=null,He(P,B,H,ee,Zt,ge,be,Te,Oe,Be,$e,Je),Ge=!0}}),Ge||He(P,B,H,ee,ue,ge,be,Te,Oe,Be)}const bn=_o|_h;function He(w,P,B,H,ee,ue,ge,be,Te,Oe,Be,Ge){Ce(w,P,B,H,ee),(Te||Oe||Ge)&&(d.save(),Te&&d.clip(Te),Oe&&d.clip(Oe)),Ge?(be&bn)==bn?(d.clip(Ge),Be&&d.clip(Be),gt(ee,ge),gn(w,ue,P)):be&_h?(gt(ee,ge),d.clip(Ge),gn(w,ue,P)):be&_o&&(d.save(),d.clip(Ge),Be&&d.clip(Be),gt(ee,ge),d.restore(),gn(w,ue,P)):(gt(ee,ge),gn(w,ue,P)),(Te||Oe||Ge)&&d.restore()}function gn(w,P,B){B>0&&(P instanceof Map?P.forEach((H,ee)=>{d.strokeStyle=Ts=ee,d.stroke(H)}):P!=null&&w&&d.stroke(P))}function gt(w,P){P instanceof Map?P.forEach((B,H)=>{d.fillStyle=Pr=H,d.fill(B)}):P!=null&&w&&d.fill(P)}function fr(w,P,B,H){let ee=M[w],ue;if(H<=0)ue=[0,0];else{let ge=ee._space=ee.space(n,w,P,B,H),be=ee._incrs=ee.incrs(n,w,P,B,H,ge);ue=Fy(P,B,be,H,ge)}return ee._found=ue}function _n(w,P,B,H,ee,ue,ge,be,Te,Oe){let Be=ge%2/2;b==1&&d.translate(Be,Be),Ce(be,ge,Te,Oe,be),d.beginPath();let Ge,st,Ct,Et,mt=ee+(H==0||H==3?-ue:ue);B==0?(st=ee,Et=mt):(Ge=ee,Ct=mt);for(let Je=0;Je<w.length;Je++)P[Je]!=null&&(B==0?Ge=Ct=w[Je]:st=Et=w[Je],d.moveTo(Ge,st),d.lineTo(Ct,Et));d.stroke(),b==1&&d.translate(-Be,-Be)}function Rs(w){let P=!0;return M.forEach((B,H)=>{if(!B.show)return;let ee=E[B.scale];if(ee.min==null){B._show&&(P=!1,B._show=!1,ct(!1));return}else B._show||(P=!1,B._show=!0,ct(!1));let ue=B.side,ge=ue%2,{min:be,max:Te}=ee,[Oe,Be]=fr(H,be,Te,ge==0?W:Ae);if(Be==0)return;let Ge=ee.distr==2,st=B._splits=B.splits(n,H,be,Te,Oe,Be,Ge),Ct=ee.distr==2?st.map($e=>ui[$e]):st,Et=ee.distr==2?ui[st[1]]-ui[st[0]]:Oe,mt=B._values=B.values(n,B.filter(n,Ct,H,Be,Et),H,Be,Et);B._rotate=ue==2?B.rotate(n,mt,H,Be):0;let Je=B._size;B._size=wi(B.size(n,mt,H,w)),Je!=null&&B._size!=Je&&(P=!1)}),P}function Wi(w){let P=!0;return Ao.forEach((B,H)=>{let ee=B(n,H,Gi,w);ee!=Pi[H]&&(P=!1),Pi[H]=ee}),P}function dr(){for(let w=0;w<M.length;w++){let P=M[w];if(!P.show||!P._show)continue;let B=P.side,H=B%2,ee,ue,ge=P.stroke(n,w),be=B==0||B==3?-1:1,[Te,Oe]=P._found;if(P.label!=null){let jn=P.labelGap*be,di=wn((P._lpos+jn)*Pt);Ie(P.labelFont[0],ge,"center",B==2?Fo:op),d.save(),H==1?(ee=ue=0,d.translate(di,wn(y+N/2)),d.rotate((B==3?-Al:Al)/2)):(ee=wn(u+x/2),ue=di);let rs=r_(P.label)?P.label(n,w,Te,Oe):P.label;d.fillText(rs,ee,ue),d.restore()}if(Oe==0)continue;let Be=E[P.scale],Ge=H==0?x:N,st=H==0?u:y,Ct=P._splits,Et=Be.distr==2?Ct.map(jn=>ui[jn]):Ct,mt=Be.distr==2?ui[Ct[1]]-ui[Ct[0]]:Te,Je=P.ticks,$e=P.border,Zt=Je.show?Je.size:0,an=wn(Zt*Pt),In=wn((P.alignTo==2?P._size-Zt-P.gap:P.gap)*Pt),kt=P._rotate*-Al/180,ln=g(P._pos*Pt),hi=(an+In)*be,Zn=ln+hi;ue=H==0?Zn:0,ee=H==1?Zn:0;let Si=P.font[0],Li=P.align==1?Os:P.align==2?su:kt>0?Os:kt<0?su:H==0?"center":B==3?su:Os,Yi=kt||H==1?"middle":B==2?Fo:op;Ie(Si,ge,Li,Yi);let fi=P.font[1]*P.lineGap,Mi=Ct.map(jn=>g(a(jn,Be,Ge,st))),Di=P._values;for(let jn=0;jn<Di.length;jn++){let di=Di[jn];if(di!=null){H==0?ee=Mi[jn]:ue=Mi[jn],di=""+di;let rs=di.indexOf(`
`)==-1?[di]:di.split(/\n/gm);for(let Jn=0;Jn<rs.length;Jn++){let gd=rs[Jn];kt?(d.save(),d.translate(ee,ue+Jn*fi),d.rotate(kt),d.fillText(gd,0,0),d.restore()):d.fillText(gd,ee,ue+Jn*fi)}}}Je.show&&_n(Mi,Je.filter(n,Et,w,Oe,mt),H,B,ln,an,Gt(Je.width*Pt,3),Je.stroke(n,w),Je.dash,Je.cap);let $i=P.grid;$i.show&&_n(Mi,$i.filter(n,Et,w,Oe,mt),H,H==0?2:1,H==0?y:u,H==0?N:x,Gt($i.width*Pt,3),$i.stroke(n,w),$i.dash,$i.cap),$e.show&&_n([ln],[1],H==0?1:0,H==0?1:2,H==1?y:u,H==1?N:x,Gt($e.width*Pt,3),$e.stroke(n,w),$e.dash,$e.cap)}Dn("drawAxes")}function ct(w){S.forEach((P,B)=>{B>0&&(P._paths=null,w&&(r==1?(P.min=null,P.max=null):P.facets.forEach(H=>{H.min=null,H.max=null})))})}let on=!1,Kn=!1,Ft=[];function vn(){Kn=!1;for(let w=0;w<Ft.length;w++)Dn(...Ft[w]);Ft.length=0}function Gn(){on||(Cx(Jf),on=!0)}function wa(w,P=!1){on=!0,Kn=P,w(n),Jf(),P&&Ft.length>0&&queueMicrotask(vn)}n.batch=wa;function Jf(){if(U&&(dt(),U=!1),K&&(ye(),K=!1),z){if(jt(p,Os,Ke),jt(p,Fo,je),jt(p,jo,W),jt(p,Jo,Ae),jt(_,Os,Ke),jt(_,Fo,je),jt(_,jo,W),jt(_,Jo,Ae),jt(f,jo,Bt),jt(f,Jo,qt),h.width=wn(Bt*Pt),h.height=wn(qt*Pt),M.forEach(({_el:w,_show:P,_size:B,_pos:H,side:ee})=>{if(w!=null)if(P){let ue=ee===3||ee===0?B:0,ge=ee%2==1;jt(w,ge?"left":"top",H-ue),jt(w,ge?"width":"height",B),jt(w,ge?"top":"left",ge?je:Ke),jt(w,ge?"height":"width",ge?Ae:W),fh(w,ms)}else _i(w,ms)}),Ts=Pr=As=j=fe=le=ce=Re=L=null,Le=1,Do(!0),Ke!=we||je!=St||W!=Ne||Ae!=Ye){ct(!1);let w=W/Ne,P=Ae/Ye;if(_e&&!G&&he.left>=0){he.left*=w,he.top*=P,Cs&&Ki(Cs,wn(he.left),0,W,Ae),Ps&&Ki(Ps,0,wn(he.top),W,Ae);for(let B=0;B<lt.length;B++){let H=lt[B];H!=null&&(Yt[B]*=w,$n[B]*=P,Ki(H,wi(Yt[B]),wi($n[B]),W,Ae))}}if(Kt.show&&!Y&&Kt.left>=0&&Kt.width>0){Kt.left*=w,Kt.width*=w,Kt.top*=P,Kt.height*=P;for(let B in Tc)jt(Is,B,Kt[B])}we=Ke,St=je,Ne=W,Ye=Ae}Dn("setSize"),z=!1}Bt>0&&qt>0&&(d.clearRect(0,0,h.width,h.height),Dn("drawClear"),T.forEach(w=>w()),Dn("draw")),Kt.show&&Y&&(Ta(Kt),Y=!1),_e&&G&&(is(null,!0,!1),G=!1),de.show&&de.live&&oe&&(Ec(),oe=!1),c||(c=!0,n.status=1,Dn("ready")),Cr=!1,on=!1}n.redraw=(w,P)=>{K=P||!1,w!==!1?Dr(A,F.min,F.max):Gn()};function Sc(w,P){let B=E[w];if(B.from==null){if(sn==0){let H=B.range(n,P.min,P.max,w);P.min=H[0],P.max=H[1]}if(P.min>P.max){let H=P.min;P.min=P.max,P.max=H}if(sn>1&&P.min!=null&&P.max!=null&&P.max-P.min<1e-16)return;w==A&&B.distr==2&&sn>0&&(P.min=Oi(P.min,e[0]),P.max=Oi(P.max,e[0]),P.min==P.max&&P.max++),q[w]=P,U=!0,Gn()}}n.setScale=Sc;let Mc,bc,Cs,Ps,Qf,ed,Ls,Ds,td,nd,$t,Jt,Lr=!1;const On=he.drag;let Pn=On.x,Ln=On.y;_e&&(he.x&&(Mc=Ei(Qv,_)),he.y&&(bc=Ei(ex,_)),F.ori==0?(Cs=Mc,Ps=bc):(Cs=bc,Ps=Mc),$t=he.left,Jt=he.top);const Kt=n.select=Mn({show:!0,over:!0,left:0,width:0,top:0,height:0},i.select),Is=Kt.show?Ei(Jv,Kt.over?_:p):null;function Ta(w,P){if(Kt.show){for(let B in w)Kt[B]=w[B],B in Tc&&jt(Is,B,w[B]);P!==!1&&Dn("setSelect")}}n.setSelect=Ta;function k0(w){if(S[w].show)ae&&fh(et[w],ms);else if(ae&&_i(et[w],ms),_e){let B=Pe?lt[0]:lt[w];B!=null&&Ki(B,-10,-10,W,Ae)}}function Dr(w,P,B){Sc(w,{min:P,max:B})}function Xi(w,P,B,H){P.focus!=null&&V0(w),P.show!=null&&S.forEach((ee,ue)=>{ue>0&&(w==ue||w==null)&&(ee.show=P.show,k0(ue),r==2?(Dr(ee.facets[0].scale,null,null),Dr(ee.facets[1].scale,null,null)):Dr(ee.scale,null,null),Gn())}),B!==!1&&Dn("setSeries",w,P),H&&Io("setSeries",n,w,P)}n.setSeries=Xi;function B0(w,P){Mn(C[w],P)}function z0(w,P){w.fill=_t(w.fill||null),w.dir=Tt(w.dir,-1),P=P??C.length,C.splice(P,0,w)}function H0(w){w==null?C.length=0:C.splice(w,1)}n.addBand=z0,n.setBand=B0,n.delBand=H0;function G0(w,P){S[w].alpha=P,_e&&lt[w]!=null&&(lt[w].style.opacity=P),ae&&et[w]&&(et[w].style.opacity=P)}let pr,Ir,ns;const Ns={focus:!0};function V0(w){if(w!=ns){let P=w==null,B=Ve.alpha!=1;S.forEach((H,ee)=>{if(r==1||ee>0){let ue=P||ee==0||ee==w;H._focus=P?null:ue,B&&G0(ee,ue?1:Ve.alpha)}}),ns=w,B&&Gn()}}ae&&tt&&ft(up,me,w=>{he._lock||(Ue(w),ns!=null&&Xi(null,Ns,!0,xn.setSeries))});function qi(w,P,B){let H=E[P];B&&(w=w/Pt-(H.ori==1?je:Ke));let ee=W;H.ori==1&&(ee=Ae,w=ee-w),H.dir==-1&&(w=ee-w);let ue=H._min,ge=H._max,be=w/ee,Te=ue+(ge-ue)*be,Oe=H.distr;return Oe==3?po(10,Te):Oe==4?_x(Te,H.asinh):Oe==100?H.bwd(Te):Te}function W0(w,P){let B=qi(w,A,P);return Oi(B,e[0],dn,pn)}n.valToIdx=w=>Oi(w,e[0]),n.posToIdx=W0,n.posToVal=qi,n.valToPos=(w,P,B)=>E[P].ori==0?s(w,E[P],B?x:W,B?u:0):o(w,E[P],B?N:Ae,B?y:0),n.setCursor=(w,P,B)=>{$t=w.left,Jt=w.top,is(null,P,B)};function id(w,P){jt(Is,Os,Kt.left=w),jt(Is,jo,Kt.width=P)}function rd(w,P){jt(Is,Fo,Kt.top=w),jt(Is,Jo,Kt.height=P)}let Po=F.ori==0?id:rd,Lo=F.ori==1?id:rd;function X0(){if(ae&&de.live)for(let w=r==2?1:0;w<S.length;w++){if(w==0&&Xe)continue;let P=de.values[w],B=0;for(let H in P)Fe[w][B++].firstChild.nodeValue=P[H]}}function Ec(w,P){if(w!=null&&(w.idxs?w.idxs.forEach((B,H)=>{ie[H]=B}):Sx(w.idx)||ie.fill(w.idx),de.idx=ie[0]),ae&&de.live){for(let B=0;B<S.length;B++)(B>0||r==1&&!Xe)&&q0(B,ie[B]);X0()}oe=!1,P!==!1&&Dn("setLegend")}n.setLegend=Ec;function q0(w,P){let B=S[w],H=w==0&&V==2?ui:e[w],ee;Xe?ee=B.values(n,w,P)??Ze:(ee=B.value(n,P==null?null:H[P],w,P),ee=ee==null?Ze:{_:ee}),de.values[w]=ee}function is(w,P,B){td=$t,nd=Jt,[$t,Jt]=he.move(n,$t,Jt),he.left=$t,he.top=Jt,_e&&(Cs&&Ki(Cs,wn($t),0,W,Ae),Ps&&Ki(Ps,0,wn(Jt),W,Ae));let H,ee=dn>pn;pr=Ht,Ir=null;let ue=F.ori==0?W:Ae,ge=F.ori==1?W:Ae;if($t<0||sn==0||ee){H=he.idx=null;for(let be=0;be<S.length;be++){let Te=lt[be];Te!=null&&Ki(Te,-10,-10,W,Ae)}tt&&Xi(null,Ns,!0,w==null&&xn.setSeries),de.live&&(ie.fill(H),oe=!0)}else{let be,Te,Oe;r==1&&(be=F.ori==0?$t:Jt,Te=qi(be,A),H=he.idx=Oi(Te,e[0],dn,pn),Oe=J(e[0][H],F,ue,0));let Be=-10,Ge=-10,st=0,Ct=0,Et=!0,mt="",Je="";for(let $e=r==2?1:0;$e<S.length;$e++){let Zt=S[$e],an=ie[$e],In=an==null?null:r==1?e[$e][an]:e[$e][1][an],kt=he.dataIdx(n,$e,H,Te),ln=kt==null?null:r==1?e[$e][kt]:e[$e][1][kt];if(oe=oe||ln!=In||kt!=an,ie[$e]=kt,$e>0&&Zt.show){let hi=kt==null?-10:kt==H?Oe:J(r==1?e[0][kt]:e[$e][0][kt],F,ue,0),Zn=ln==null?-10:k(ln,r==1?E[Zt.scale]:E[Zt.facets[1].scale],ge,0);if(tt&&ln!=null){let Si=F.ori==1?$t:Jt,Li=Tn(Ve.dist(n,$e,kt,Zn,Si));if(Li<pr){let Yi=Ve.bias;if(Yi!=0){let fi=qi(Si,Zt.scale),Mi=ln>=0?1:-1,Di=fi>=0?1:-1;Di==Mi&&(Di==1?Yi==1?ln>=fi:ln<=fi:Yi==1?ln<=fi:ln>=fi)&&(pr=Li,Ir=$e)}else pr=Li,Ir=$e}}if(oe||Pe){let Si,Li;F.ori==0?(Si=hi,Li=Zn):(Si=Zn,Li=hi);let Yi,fi,Mi,Di,$i,jn,di=!0,rs=Se.bbox;if(rs!=null){di=!1;let Jn=rs(n,$e);Mi=Jn.left,Di=Jn.top,Yi=Jn.width,fi=Jn.height}else Mi=Si,Di=Li,Yi=fi=Se.size(n,$e);if(jn=Se.fill(n,$e),$i=Se.stroke(n,$e),Pe)$e==Ir&&pr<=Ve.prox&&(Be=Mi,Ge=Di,st=Yi,Ct=fi,Et=di,mt=jn,Je=$i);else{let Jn=lt[$e];Jn!=null&&(Yt[$e]=Mi,$n[$e]=Di,_p(Jn,Yi,fi,di),mp(Jn,jn,$i),Ki(Jn,wi(Mi),wi(Di),W,Ae))}}}}if(Pe){let $e=Ve.prox,Zt=ns==null?pr<=$e:pr>$e||Ir!=ns;if(oe||Zt){let an=lt[0];an!=null&&(Yt[0]=Be,$n[0]=Ge,_p(an,st,Ct,Et),mp(an,mt,Je),Ki(an,wi(Be),wi(Ge),W,Ae))}}}if(Kt.show&&Lr)if(w!=null){let[be,Te]=xn.scales,[Oe,Be]=xn.match,[Ge,st]=w.cursor.sync.scales,Ct=w.cursor.drag;if(Pn=Ct._x,Ln=Ct._y,Pn||Ln){let{left:Et,top:mt,width:Je,height:$e}=w.select,Zt=w.scales[Ge].ori,an=w.posToVal,In,kt,ln,hi,Zn,Si=be!=null&&Oe(be,Ge),Li=Te!=null&&Be(Te,st);Si&&Pn?(Zt==0?(In=Et,kt=Je):(In=mt,kt=$e),ln=E[be],hi=J(an(In,Ge),ln,ue,0),Zn=J(an(In+kt,Ge),ln,ue,0),Po(Bi(hi,Zn),Tn(Zn-hi))):Po(0,ue),Li&&Ln?(Zt==1?(In=Et,kt=Je):(In=mt,kt=$e),ln=E[Te],hi=k(an(In,st),ln,ge,0),Zn=k(an(In+kt,st),ln,ge,0),Lo(Bi(hi,Zn),Tn(Zn-hi))):Lo(0,ge)}else Ac()}else{let be=Tn(td-Qf),Te=Tn(nd-ed);if(F.ori==1){let st=be;be=Te,Te=st}Pn=On.x&&be>=On.dist,Ln=On.y&&Te>=On.dist;let Oe=On.uni;Oe!=null?Pn&&Ln&&(Pn=be>=Oe,Ln=Te>=Oe,!Pn&&!Ln&&(Te>be?Ln=!0:Pn=!0)):On.x&&On.y&&(Pn||Ln)&&(Pn=Ln=!0);let Be,Ge;Pn&&(F.ori==0?(Be=Ls,Ge=$t):(Be=Ds,Ge=Jt),Po(Bi(Be,Ge),Tn(Ge-Be)),Ln||Lo(0,ge)),Ln&&(F.ori==1?(Be=Ls,Ge=$t):(Be=Ds,Ge=Jt),Lo(Bi(Be,Ge),Tn(Ge-Be)),Pn||Po(0,ue)),!Pn&&!Ln&&(Po(0,0),Lo(0,0))}if(On._x=Pn,On._y=Ln,w==null){if(B){if(md!=null){let[be,Te]=xn.scales;xn.values[0]=be!=null?qi(F.ori==0?$t:Jt,be):null,xn.values[1]=Te!=null?qi(F.ori==1?$t:Jt,Te):null}Io(ou,n,$t,Jt,W,Ae,H)}if(tt){let be=B&&xn.setSeries,Te=Ve.prox;ns==null?pr<=Te&&Xi(Ir,Ns,!0,be):pr>Te?Xi(null,Ns,!0,be):Ir!=ns&&Xi(Ir,Ns,!0,be)}}oe&&(de.idx=H,Ec()),P!==!1&&Dn("setCursor")}let Nr=null;Object.defineProperty(n,"rect",{get(){return Nr==null&&Do(!1),Nr}});function Do(w=!1){w?Nr=null:(Nr=_.getBoundingClientRect(),Dn("syncRect",Nr))}function sd(w,P,B,H,ee,ue,ge){he._lock||Lr&&w!=null&&w.movementX==0&&w.movementY==0||(wc(w,P,B,H,ee,ue,ge,!1,w!=null),w!=null?is(null,!0,!0):is(P,!0,!1))}function wc(w,P,B,H,ee,ue,ge,be,Te){if(Nr==null&&Do(!1),Ue(w),w!=null)B=w.clientX-Nr.left,H=w.clientY-Nr.top;else{if(B<0||H<0){$t=-10,Jt=-10;return}let[Oe,Be]=xn.scales,Ge=P.cursor.sync,[st,Ct]=Ge.values,[Et,mt]=Ge.scales,[Je,$e]=xn.match,Zt=P.axes[0].side%2==1,an=F.ori==0?W:Ae,In=F.ori==1?W:Ae,kt=Zt?ue:ee,ln=Zt?ee:ue,hi=Zt?H:B,Zn=Zt?B:H;if(Et!=null?B=Je(Oe,Et)?a(st,E[Oe],an,0):-10:B=an*(hi/kt),mt!=null?H=$e(Be,mt)?a(Ct,E[Be],In,0):-10:H=In*(Zn/ln),F.ori==1){let Si=B;B=H,H=Si}}Te&&(P==null||P.cursor.event.type==ou)&&((B<=1||B>=W-1)&&(B=fs(B,W)),(H<=1||H>=Ae-1)&&(H=fs(H,Ae))),be?(Qf=B,ed=H,[Ls,Ds]=he.move(n,B,H)):($t=B,Jt=H)}const Tc={width:0,height:0,left:0,top:0};function Ac(){Ta(Tc,!1)}let od,ad,ld,cd;function ud(w,P,B,H,ee,ue,ge){Lr=!0,Pn=Ln=On._x=On._y=!1,wc(w,P,B,H,ee,ue,ge,!0,!1),w!=null&&(ft(au,uh,hd,!1),Io(lp,n,Ls,Ds,W,Ae,null));let{left:be,top:Te,width:Oe,height:Be}=Kt;od=be,ad=Te,ld=Oe,cd=Be}function hd(w,P,B,H,ee,ue,ge){Lr=On._x=On._y=!1,wc(w,P,B,H,ee,ue,ge,!1,!0);let{left:be,top:Te,width:Oe,height:Be}=Kt,Ge=Oe>0||Be>0,st=od!=be||ad!=Te||ld!=Oe||cd!=Be;if(Ge&&st&&Ta(Kt),On.setScale&&Ge&&st){let Ct=be,Et=Oe,mt=Te,Je=Be;if(F.ori==1&&(Ct=Te,Et=Be,mt=be,Je=Oe),Pn&&Dr(A,qi(Ct,A),qi(Ct+Et,A)),Ln)for(let $e in E){let Zt=E[$e];$e!=A&&Zt.from==null&&Zt.min!=Ht&&Dr($e,qi(mt+Je,$e),qi(mt,$e))}Ac()}else he.lock&&(he._lock=!he._lock,is(P,!0,w!=null));w!=null&&(Xt(au,uh),Io(au,n,$t,Jt,W,Ae,null))}function Y0(w,P,B,H,ee,ue,ge){if(he._lock)return;Ue(w);let be=Lr;if(Lr){let Te=!0,Oe=!0,Be=10,Ge,st;F.ori==0?(Ge=Pn,st=Ln):(Ge=Ln,st=Pn),Ge&&st&&(Te=$t<=Be||$t>=W-Be,Oe=Jt<=Be||Jt>=Ae-Be),Ge&&Te&&($t=$t<Ls?0:W),st&&Oe&&(Jt=Jt<Ds?0:Ae),is(null,!0,!0),Lr=!1}$t=-10,Jt=-10,ie.fill(null),is(null,!0,!0),be&&(Lr=be)}function fd(w,P,B,H,ee,ue,ge){he._lock||(Ue(w),Co(),Ac(),w!=null&&Io(hp,n,$t,Jt,W,Ae,null))}function dd(){M.forEach(Oy),I(n.width,n.height,!0)}_s(Xl,lo,dd);const Us={};Us.mousedown=ud,Us.mousemove=sd,Us.mouseup=hd,Us.dblclick=fd,Us.setSeries=(w,P,B,H)=>{let ee=xn.match[2];B=ee(n,P,B),B!=-1&&Xi(B,H,!0,!1)},_e&&(ft(lp,_,ud),ft(ou,_,sd),ft(cp,_,w=>{Ue(w),Do(!1)}),ft(up,_,Y0),ft(hp,_,fd),vh.add(n),n.syncRect=Do);const Aa=n.hooks=i.hooks||{};function Dn(w,P,B){Kn?Ft.push([w,P,B]):w in Aa&&Aa[w].forEach(H=>{H.call(null,n,P,B)})}(i.plugins||[]).forEach(w=>{for(let P in w.hooks)Aa[P]=(Aa[P]||[]).concat(w.hooks[P])});const pd=(w,P,B)=>B,xn=Mn({key:null,setSeries:!1,filters:{pub:Mp,sub:Mp},scales:[A,S[1]?S[1].scale:null],match:[bp,bp,pd],values:[null,null]},he.sync);xn.match.length==2&&xn.match.push(pd),he.sync=xn;const md=xn.key,Rc=R_(md);function Io(w,P,B,H,ee,ue,ge){xn.filters.pub(w,P,B,H,ee,ue,ge)&&Rc.pub(w,P,B,H,ee,ue,ge)}Rc.sub(n);function $0(w,P,B,H,ee,ue,ge){xn.filters.sub(w,P,B,H,ee,ue,ge)&&Us[w](null,P,B,H,ee,ue,ge)}n.pub=$0;function K0(){Rc.unsub(n),vh.delete(n),rn.clear(),dh(Xl,lo,dd),l.remove(),me?.remove(),Dn("destroy")}n.destroy=K0;function Cc(){Dn("init",i,e),Ro(e||i.data,!1),q[A]?Sc(A,q[A]):Co(),Y=Kt.show&&(Kt.width>0||Kt.height>0),G=oe=!0,I(i.width,i.height)}return S.forEach(ws),M.forEach(ur),t?t instanceof HTMLElement?(t.appendChild(l),Cc()):t(n,Cc):Cc(),n}Yn.assign=Mn;Yn.fmtNum=bf;Yn.rangeNum=ql;Yn.rangeLog=cc;Yn.rangeAsinh=Sf;Yn.orient=bs;Yn.pxRatio=Pt;Yn.join=Rx;Yn.fmtDate=wf,Yn.tzDate=Bx;Yn.sync=R_;{Yn.addGap=Sy,Yn.clipGaps=fc;let i=Yn.paths={points:N_};i.linear=F_,i.stepped=Ey,i.bars=wy,i.spline=Ay}function ky(i,e,t){const n=r=>{let s=0,o=i.length;for(;s<o;){const a=s+o>>1;i[a]<r?s=a+1:o=a}return s};return[Math.max(0,n(e)-1),Math.min(i.length,n(t)+1)]}function By(i,e,t,n=0,r=i.length){n=Math.max(0,n),r=Math.min(i.length,r);const s=Math.max(0,r-n);if(t=Math.max(1,Math.floor(t)),s<=2*t){const l=new Float64Array(s);for(let h=0;h<s;h++)l[h]=i[n+h];return{x:l,ys:e.map(h=>{const d=new Float64Array(s);for(let f=0;f<s;f++)d[f]=h[n+f];return d})}}const o=2*t,a=new Float64Array(o),c=e.map(()=>new Float64Array(o));for(let l=0;l<t;l++){const h=n+Math.floor(l*s/t),d=n+Math.floor((l+1)*s/t);a[2*l]=i[h],a[2*l+1]=i[d-1];for(let f=0;f<e.length;f++){const p=e[f];let _=1/0,b=-1/0,g=h,v=h;for(let M=h;M<d;M++){const E=p[M];E<_&&(_=E,g=M),E>b&&(b=E,v=M)}_===1/0&&(_=NaN,b=NaN);const S=c[f];g<=v?(S[2*l]=_,S[2*l+1]=b):(S[2*l]=b,S[2*l+1]=_)}}return{x:a,ys:c}}const fu=["#1f77b4","#ff7f0e","#2ca02c","#d62728","#9467bd","#8c564b","#e377c2","#7f7f7f","#17becf","#bcbd22","#393b79","#637939"],du=["#d62728","#2ca02c","#1f77b4"];class zy{constructor(e){this.root=e}root;panels=[];syncing=!1;duration=1;onSeek=null;onHover=null;draws=0;destroy(){for(const e of this.panels)e.u.destroy();this.panels=[],this.root.replaceChildren()}set(e,t){this.destroy(),this.duration=t;const n=Math.max(300,Math.floor((this.root.clientWidth-10)/2));for(const r of e){const s=document.createElement("div");s.className="plot",s.dataset.plot=r.id;const o=document.createElement("h4");if(o.textContent=`${r.title} [${r.unit}]`,r.note){const d=document.createElement("span");d.className="muted",d.style.fontWeight="400",d.textContent=` · ${r.note}`,o.appendChild(d)}s.appendChild(o),this.root.appendChild(s);const a={spec:r,head:document.createElement("div"),hovering:!1},c={width:n,height:170,cursor:{sync:{key:"vss",setSeries:!1},drag:{x:!0,y:!1,setScale:!0},bind:{dblclick:()=>()=>null},points:{size:5},y:!1},scales:{x:{time:!1,auto:!1,range:(d,f,p)=>[f,p]},y:{auto:!0,range:(d,f,p)=>this.yRange(r,f,p)}},axes:[{size:30,values:(d,f)=>f.map(p=>`${+p.toFixed(2)}s`)},{size:52}],legend:{live:!0},series:[{label:"t [s]",value:(d,f)=>f==null?"—":f.toFixed(3)},...r.names.map((d,f)=>({label:d,stroke:r.colors[f%r.colors.length],width:1,points:{show:!1},value:(p,_)=>_==null?"—":Hy(_)}))],hooks:{setScale:[(d,f)=>{f==="x"&&this.onScale(a,d)}],draw:[d=>this.drawLimits(d,r)],setCursor:[d=>{a.hovering&&d.cursor.left!==void 0&&d.cursor.left>=0&&this.onHover?.(d.posToVal(d.cursor.left,"x"))}]}},l=this.decimated(r,0,t,n);a.u=new Yn(c,l,s),a.head.className="playhead",a.u.over.appendChild(a.head);let h=0;a.u.over.addEventListener("mousedown",d=>{h=d.clientX}),a.u.over.addEventListener("mouseup",d=>{if(Math.abs(d.clientX-h)<4){const f=a.u.over.getBoundingClientRect();this.onSeek?.(a.u.posToVal(d.clientX-f.left,"x"))}}),a.u.over.addEventListener("dblclick",()=>this.setRange(0,this.duration)),a.u.over.addEventListener("mouseenter",()=>{a.hovering=!0}),a.u.over.addEventListener("mouseleave",()=>{a.hovering=!1,this.onHover?.(null)}),this.panels.push(a),a.u.setScale("x",{min:0,max:t})}}resize(){const e=Math.max(300,Math.floor((this.root.clientWidth-10)/2));for(const t of this.panels)Math.abs(t.u.width-e)>2&&t.u.setSize({width:e,height:170})}yRange(e,t,n){if(e.includeLimits)for(const s of e.limits)t=Math.min(t,s.value),n=Math.max(n,s.value);if(!Number.isFinite(t)||!Number.isFinite(n))return[0,1];const r=(n-t)*.06||Math.abs(n)*.1||1;return[t-r,n+r]}decimated(e,t,n,r){const[s,o]=ky(e.x,t,n),a=By(e.x,e.ys,Math.max(50,r-60),s,o);return[a.x,...a.ys]}onScale(e,t){if(this.syncing)return;const{min:n,max:r}=t.scales.x;if(!(n===void 0||r===void 0||n===null||r===null)){this.syncing=!0;try{for(const s of this.panels)s!==e&&(s.u.scales.x.min!==n||s.u.scales.x.max!==r)&&s.u.setScale("x",{min:n,max:r}),s.u.setData(this.decimated(s.spec,n,r,s.u.width),!1),this.draws++}finally{this.syncing=!1}}}setRange(e,t){const n=this.panels[0];n&&n.u.setScale("x",{min:e,max:t})}drawLimits(e,t){const n=e.ctx,{min:r,max:s}=e.scales.y;if(!(r===void 0||s===void 0)){n.save(),n.lineWidth=1*devicePixelRatio,n.font=`${10*devicePixelRatio}px system-ui, sans-serif`;for(const o of t.limits){if(o.value<r||o.value>s)continue;const a=e.valToPos(o.value,"y",!0);n.strokeStyle=o.color,n.setLineDash((o.dash??[6,4]).map(c=>c*devicePixelRatio)),n.beginPath(),n.moveTo(e.bbox.left,a),n.lineTo(e.bbox.left+e.bbox.width,a),n.stroke(),n.fillStyle=o.color,n.textAlign="right",n.fillText(o.label,e.bbox.left+e.bbox.width-4*devicePixelRatio,a-3*devicePixelRatio)}n.restore()}}setTime(e){this.movePlayheads(e),this.moveCursor(e)}movePlayheads(e){for(const t of this.panels){const n=t.u.valToPos(e,"x");t.head.style.transform=`translateX(${n}px)`,t.head.style.display=n<0||n>t.u.over.clientWidth?"none":""}}moveCursor(e){if(!this.panels.some(t=>t.hovering))for(const t of this.panels)t.u.setCursor({left:t.u.valToPos(e,"x"),top:10},!1)}get count(){return this.panels.length}seriesCounts(){return Object.fromEntries(this.panels.map(e=>[e.spec.id,e.u.series.length-1]))}}function Hy(i){const e=Math.abs(i);return e>=100?i.toFixed(1):e>=1?i.toFixed(3):i.toFixed(4)}const Df="187",co={ROTATE:0,DOLLY:1,PAN:2},io={ROTATE:0,PAN:1,DOLLY_PAN:2,DOLLY_ROTATE:3},Gy=0,Xp=1,Vy=2,Rl=1,Wy=2,ea=3,Ss=0,ci=1,nr=2,uo=0,la=1,qp=2,Yp=3,$p=4,Xy=5,no=100,qy=101,Yy=102,$y=103,Ky=104,Zy=200,jy=201,Jy=202,Qy=203,z_=204,H_=205,eS=206,tS=207,nS=208,iS=209,rS=210,sS=211,oS=212,aS=213,lS=214,yh=0,Sh=1,Mh=2,da=3,bh=4,Eh=5,wh=6,Th=7,If=0,cS=1,uS=2,wr=0,G_=1,V_=2,W_=3,X_=4,q_=5,Y_=6,$_=7,K_=300,vo=301,pa=302,pu=303,mu=304,Ah=1e3,Mr=1001,Rh=1002,Hn=1003,hS=1004,ka=1005,li=1006,gu=1007,Yr=1008,vi=1009,Z_=1010,j_=1011,ma=1012,Nf=1013,ar=1014,zi=1015,lr=1016,Uf=1017,Ff=1018,xo=1020,J_=35902,Q_=35899,e0=1021,t0=1022,rr=1023,Jr=1026,$r=1027,Of=1028,kf=1029,Ms=1030,Bf=1031,zf=1033,Cl=33776,Pl=33777,Ll=33778,Dl=33779,Ch=35840,Ph=35841,Lh=35842,Dh=35843,Ih=36196,Nh=37492,Uh=37496,Fh=37488,Oh=37489,$l=37490,kh=37491,Bh=37808,zh=37809,Hh=37810,Gh=37811,Vh=37812,Wh=37813,Xh=37814,qh=37815,Yh=37816,$h=37817,Kh=37818,Zh=37819,jh=37820,Jh=37821,Qh=36492,ef=36494,tf=36495,nf=36283,rf=36284,Kl=36285,sf=36286,fS=3200,of=0,dS=1,qr="",Ti="srgb",Zl="srgb-linear",jl="linear",Ot="srgb",_u=7680,pS=519,mS=512,gS=513,_S=514,n0=515,vS=516,xS=517,i0=518,r0=519,s0=35044,Kp="300 es",Hi=2e3,ga=2001;function yS(i){for(let e=i.length-1;e>=0;--e)if(i[e]>=65535)return!0;return!1}function Jl(i){return document.createElementNS("http://www.w3.org/1999/xhtml",i)}function SS(){const i=Jl("canvas");return i.style.display="block",i}const Zp={};function Ql(...i){const e="THREE."+i.shift();console.log(e,...i)}function o0(i){const e=i[0];if(typeof e=="string"&&e.startsWith("TSL:")){const t=i[1];t&&t.isStackTrace?i[0]+=" "+t.getLocation():i[1]='Stack trace not available. Enable "THREE.Node.captureStackTrace" to capture stack traces.'}return i}function Qe(...i){i=o0(i);const e="THREE."+i.shift();{const t=i[0];t&&t.isStackTrace?console.warn(t.getError(e)):console.warn(e,...i)}}function wt(...i){i=o0(i);const e="THREE."+i.shift();{const t=i[0];t&&t.isStackTrace?console.error(t.getError(e)):console.error(e,...i)}}function Il(...i){const e=i.join(" ");e in Zp||(Zp[e]=!0,Qe(...i))}function MS(i,e,t){return new Promise(function(n,r){function s(){switch(i.clientWaitSync(e,i.SYNC_FLUSH_COMMANDS_BIT,0)){case i.WAIT_FAILED:r();break;case i.TIMEOUT_EXPIRED:setTimeout(s,t);break;default:n()}}setTimeout(s,t)})}const bS={[yh]:yh,[Mh]:wh,[bh]:bh,[da]:Eh,[Sh]:Sh,[wh]:Mh,[Th]:Th,[Eh]:da};class es{addEventListener(e,t){this._listeners===void 0&&(this._listeners={});const n=this._listeners;n[e]===void 0&&(n[e]=[]),n[e].indexOf(t)===-1&&n[e].push(t)}hasEventListener(e,t){const n=this._listeners;return n===void 0?!1:n[e]!==void 0&&n[e].indexOf(t)!==-1}removeEventListener(e,t){const n=this._listeners;if(n===void 0)return;const r=n[e];if(r!==void 0){const s=r.indexOf(t);s!==-1&&r.splice(s,1)}}dispatchEvent(e){const t=this._listeners;if(t===void 0)return;const n=t[e.type];if(n!==void 0){e.target=this;const r=n.slice(0);for(let s=0,o=r.length;s<o;s++)r[s].call(this,e);e.target=null}}}const Wn=["00","01","02","03","04","05","06","07","08","09","0a","0b","0c","0d","0e","0f","10","11","12","13","14","15","16","17","18","19","1a","1b","1c","1d","1e","1f","20","21","22","23","24","25","26","27","28","29","2a","2b","2c","2d","2e","2f","30","31","32","33","34","35","36","37","38","39","3a","3b","3c","3d","3e","3f","40","41","42","43","44","45","46","47","48","49","4a","4b","4c","4d","4e","4f","50","51","52","53","54","55","56","57","58","59","5a","5b","5c","5d","5e","5f","60","61","62","63","64","65","66","67","68","69","6a","6b","6c","6d","6e","6f","70","71","72","73","74","75","76","77","78","79","7a","7b","7c","7d","7e","7f","80","81","82","83","84","85","86","87","88","89","8a","8b","8c","8d","8e","8f","90","91","92","93","94","95","96","97","98","99","9a","9b","9c","9d","9e","9f","a0","a1","a2","a3","a4","a5","a6","a7","a8","a9","aa","ab","ac","ad","ae","af","b0","b1","b2","b3","b4","b5","b6","b7","b8","b9","ba","bb","bc","bd","be","bf","c0","c1","c2","c3","c4","c5","c6","c7","c8","c9","ca","cb","cc","cd","ce","cf","d0","d1","d2","d3","d4","d5","d6","d7","d8","d9","da","db","dc","dd","de","df","e0","e1","e2","e3","e4","e5","e6","e7","e8","e9","ea","eb","ec","ed","ee","ef","f0","f1","f2","f3","f4","f5","f6","f7","f8","f9","fa","fb","fc","fd","fe","ff"];let jp=1234567;const ho=Math.PI/180,_a=180/Math.PI;function ts(){const i=Math.random()*4294967295|0,e=Math.random()*4294967295|0,t=Math.random()*4294967295|0,n=Math.random()*4294967295|0;return(Wn[i&255]+Wn[i>>8&255]+Wn[i>>16&255]+Wn[i>>24&255]+"-"+Wn[e&255]+Wn[e>>8&255]+"-"+Wn[e>>16&15|64]+Wn[e>>24&255]+"-"+Wn[t&63|128]+Wn[t>>8&255]+"-"+Wn[t>>16&255]+Wn[t>>24&255]+Wn[n&255]+Wn[n>>8&255]+Wn[n>>16&255]+Wn[n>>24&255]).toLowerCase()}function ot(i,e,t){return Math.max(e,Math.min(t,i))}function Hf(i,e){return(i%e+e)%e}function ES(i,e,t,n,r){return n+(i-e)*(r-n)/(t-e)}function wS(i,e,t){return i!==e?(t-i)/(e-i):0}function ca(i,e,t){return(1-t)*i+t*e}function TS(i,e,t,n){return ca(i,e,1-Math.exp(-t*n))}function AS(i,e=1){return e-Math.abs(Hf(i,e*2)-e)}function RS(i,e,t){return i<=e?0:i>=t?1:(i=(i-e)/(t-e),i*i*(3-2*i))}function CS(i,e,t){return i<=e?0:i>=t?1:(i=(i-e)/(t-e),i*i*i*(i*(i*6-15)+10))}function PS(i,e){return i+Math.floor(Math.random()*(e-i+1))}function LS(i,e){return i+Math.random()*(e-i)}function DS(i){return i*(.5-Math.random())}function IS(i){i!==void 0&&(jp=i);let e=jp+=1831565813;return e=Math.imul(e^e>>>15,e|1),e^=e+Math.imul(e^e>>>7,e|61),((e^e>>>14)>>>0)/4294967296}function NS(i){return i*ho}function US(i){return i*_a}function FS(i){return i>0&&Number.isInteger(i)&&2**Math.round(Math.log2(i))===i}function OS(i){return Math.pow(2,Math.ceil(Math.log(i)/Math.LN2))}function a0(i){return Math.pow(2,Math.floor(Math.log(i)/Math.LN2))}function kS(i,e,t,n,r){const s=Math.cos,o=Math.sin,a=s(t/2),c=o(t/2),l=s((e+n)/2),h=o((e+n)/2),d=s((e-n)/2),f=o((e-n)/2),p=s((n-e)/2),_=o((n-e)/2);switch(r){case"XYX":i.set(a*h,c*d,c*f,a*l);break;case"YZY":i.set(c*f,a*h,c*d,a*l);break;case"ZXZ":i.set(c*d,c*f,a*h,a*l);break;case"XZX":i.set(a*h,c*_,c*p,a*l);break;case"YXY":i.set(c*p,a*h,c*_,a*l);break;case"ZYZ":i.set(c*_,c*p,a*h,a*l);break;default:Qe("MathUtils: .setQuaternionFromProperEuler() encountered an unknown order: "+r)}}function gc(i){switch(i.constructor){case Uint32Array:return 4294967295;case Uint16Array:return 65535;case Uint8Array:case Uint8ClampedArray:return 255;case Int32Array:return 2147483647;case Int16Array:return 32767;case Int8Array:return 127;default:return}}function Gf(i,e){if(e.constructor===Float32Array)return i;const t=gc(e);if(t===void 0)throw new Error("THREE.MathUtils: Invalid component type.");return Math.max(i/t,-1)}function Vf(i,e){if(e.constructor===Float32Array)return i;const t=gc(e);if(t===void 0)throw new Error("THREE.MathUtils: Invalid component type.");return Math.round(i*t)}const l0={DEG2RAD:ho,RAD2DEG:_a,generateUUID:ts,clamp:ot,euclideanModulo:Hf,mapLinear:ES,inverseLerp:wS,lerp:ca,damp:TS,pingpong:AS,smoothstep:RS,smootherstep:CS,randInt:PS,randFloat:LS,randFloatSpread:DS,seededRandom:IS,degToRad:NS,radToDeg:US,isPowerOfTwo:FS,ceilPowerOfTwo:OS,floorPowerOfTwo:a0,setQuaternionFromProperEuler:kS,normalize:Vf,denormalize:Gf};class nt{static{this.prototype.isVector2=!0}constructor(e=0,t=0){this.x=e,this.y=t}get width(){return this.x}set width(e){this.x=e}get height(){return this.y}set height(e){this.y=e}set(e,t){return this.x=e,this.y=t,this}setScalar(e){return this.x=e,this.y=e,this}setX(e){return this.x=e,this}setY(e){return this.y=e,this}setComponent(e,t){switch(e){case 0:this.x=t;break;case 1:this.y=t;break;default:throw new Error("THREE.Vector2: index is out of range: "+e)}return this}getComponent(e){switch(e){case 0:return this.x;case 1:return this.y;default:throw new Error("THREE.Vector2: index is out of range: "+e)}}clone(){return new this.constructor(this.x,this.y)}copy(e){return this.x=e.x,this.y=e.y,this}add(e){return this.x+=e.x,this.y+=e.y,this}addScalar(e){return this.x+=e,this.y+=e,this}addVectors(e,t){return this.x=e.x+t.x,this.y=e.y+t.y,this}addScaledVector(e,t){return this.x+=e.x*t,this.y+=e.y*t,this}sub(e){return this.x-=e.x,this.y-=e.y,this}subScalar(e){return this.x-=e,this.y-=e,this}subVectors(e,t){return this.x=e.x-t.x,this.y=e.y-t.y,this}multiply(e){return this.x*=e.x,this.y*=e.y,this}multiplyScalar(e){return this.x*=e,this.y*=e,this}divide(e){return this.x/=e.x,this.y/=e.y,this}divideScalar(e){return this.multiplyScalar(1/e)}applyMatrix3(e){const t=this.x,n=this.y,r=e.elements;return this.x=r[0]*t+r[3]*n+r[6],this.y=r[1]*t+r[4]*n+r[7],this}min(e){return this.x=Math.min(this.x,e.x),this.y=Math.min(this.y,e.y),this}max(e){return this.x=Math.max(this.x,e.x),this.y=Math.max(this.y,e.y),this}clamp(e,t){return this.x=ot(this.x,e.x,t.x),this.y=ot(this.y,e.y,t.y),this}clampScalar(e,t){return this.x=ot(this.x,e,t),this.y=ot(this.y,e,t),this}clampLength(e,t){const n=this.length();return this.divideScalar(n||1).multiplyScalar(ot(n,e,t))}floor(){return this.x=Math.floor(this.x),this.y=Math.floor(this.y),this}ceil(){return this.x=Math.ceil(this.x),this.y=Math.ceil(this.y),this}round(){return this.x=Math.round(this.x),this.y=Math.round(this.y),this}roundToZero(){return this.x=Math.trunc(this.x),this.y=Math.trunc(this.y),this}negate(){return this.x=-this.x,this.y=-this.y,this}dot(e){return this.x*e.x+this.y*e.y}cross(e){return this.x*e.y-this.y*e.x}lengthSq(){return this.x*this.x+this.y*this.y}length(){return Math.sqrt(this.x*this.x+this.y*this.y)}manhattanLength(){return Math.abs(this.x)+Math.abs(this.y)}normalize(){return this.divideScalar(this.length()||1)}angle(){return Math.atan2(-this.y,-this.x)+Math.PI}angleTo(e){const t=Math.sqrt(this.lengthSq()*e.lengthSq());if(t===0)return Math.PI/2;const n=this.dot(e)/t;return Math.acos(ot(n,-1,1))}distanceTo(e){return Math.sqrt(this.distanceToSquared(e))}distanceToSquared(e){const t=this.x-e.x,n=this.y-e.y;return t*t+n*n}manhattanDistanceTo(e){return Math.abs(this.x-e.x)+Math.abs(this.y-e.y)}setLength(e){return this.normalize().multiplyScalar(e)}lerp(e,t){return this.x+=(e.x-this.x)*t,this.y+=(e.y-this.y)*t,this}lerpVectors(e,t,n){return this.x=e.x+(t.x-e.x)*n,this.y=e.y+(t.y-e.y)*n,this}equals(e){return e.x===this.x&&e.y===this.y}fromArray(e,t=0){return this.x=e[t],this.y=e[t+1],this}toArray(e=[],t=0){return e[t]=this.x,e[t+1]=this.y,e}fromBufferAttribute(e,t){return this.x=e.getX(t),this.y=e.getY(t),this}rotateAround(e,t){const n=Math.cos(t),r=Math.sin(t),s=this.x-e.x,o=this.y-e.y;return this.x=s*n-o*r+e.x,this.y=s*r+o*n+e.y,this}random(){return this.x=Math.random(),this.y=Math.random(),this}*[Symbol.iterator](){yield this.x,yield this.y}}class Fn{constructor(e=0,t=0,n=0,r=1){this.isQuaternion=!0,this._x=e,this._y=t,this._z=n,this._w=r}static slerpFlat(e,t,n,r,s,o,a){let c=n[r+0],l=n[r+1],h=n[r+2],d=n[r+3],f=s[o+0],p=s[o+1],_=s[o+2],b=s[o+3];if(d!==b||c!==f||l!==p||h!==_){let g=c*f+l*p+h*_+d*b;g<0&&(f=-f,p=-p,_=-_,b=-b,g=-g);let v=1-a;if(g<.9995){const S=Math.acos(g),M=Math.sin(S);v=Math.sin(v*S)/M,a=Math.sin(a*S)/M,c=c*v+f*a,l=l*v+p*a,h=h*v+_*a,d=d*v+b*a}else{c=c*v+f*a,l=l*v+p*a,h=h*v+_*a,d=d*v+b*a;const S=1/Math.sqrt(c*c+l*l+h*h+d*d);c*=S,l*=S,h*=S,d*=S}}e[t]=c,e[t+1]=l,e[t+2]=h,e[t+3]=d}static multiplyQuaternionsFlat(e,t,n,r,s,o){const a=n[r],c=n[r+1],l=n[r+2],h=n[r+3],d=s[o],f=s[o+1],p=s[o+2],_=s[o+3];return e[t]=a*_+h*d+c*p-l*f,e[t+1]=c*_+h*f+l*d-a*p,e[t+2]=l*_+h*p+a*f-c*d,e[t+3]=h*_-a*d-c*f-l*p,e}get x(){return this._x}set x(e){this._x=e,this._onChangeCallback()}get y(){return this._y}set y(e){this._y=e,this._onChangeCallback()}get z(){return this._z}set z(e){this._z=e,this._onChangeCallback()}get w(){return this._w}set w(e){this._w=e,this._onChangeCallback()}set(e,t,n,r){return this._x=e,this._y=t,this._z=n,this._w=r,this._onChangeCallback(),this}clone(){return new this.constructor(this._x,this._y,this._z,this._w)}copy(e){return this._x=e.x,this._y=e.y,this._z=e.z,this._w=e.w,this._onChangeCallback(),this}setFromEuler(e,t=!0){const n=e._x,r=e._y,s=e._z,o=e._order,a=Math.cos,c=Math.sin,l=a(n/2),h=a(r/2),d=a(s/2),f=c(n/2),p=c(r/2),_=c(s/2);switch(o){case"XYZ":this._x=f*h*d+l*p*_,this._y=l*p*d-f*h*_,this._z=l*h*_+f*p*d,this._w=l*h*d-f*p*_;break;case"YXZ":this._x=f*h*d+l*p*_,this._y=l*p*d-f*h*_,this._z=l*h*_-f*p*d,this._w=l*h*d+f*p*_;break;case"ZXY":this._x=f*h*d-l*p*_,this._y=l*p*d+f*h*_,this._z=l*h*_+f*p*d,this._w=l*h*d-f*p*_;break;case"ZYX":this._x=f*h*d-l*p*_,this._y=l*p*d+f*h*_,this._z=l*h*_-f*p*d,this._w=l*h*d+f*p*_;break;case"YZX":this._x=f*h*d+l*p*_,this._y=l*p*d+f*h*_,this._z=l*h*_-f*p*d,this._w=l*h*d-f*p*_;break;case"XZY":this._x=f*h*d-l*p*_,this._y=l*p*d-f*h*_,this._z=l*h*_+f*p*d,this._w=l*h*d+f*p*_;break;default:Qe("Quaternion: .setFromEuler() encountered an unknown order: "+o)}return t===!0&&this._onChangeCallback(),this}setFromAxisAngle(e,t){const n=t/2,r=Math.sin(n);return this._x=e.x*r,this._y=e.y*r,this._z=e.z*r,this._w=Math.cos(n),this._onChangeCallback(),this}setFromRotationMatrix(e){const t=e.elements,n=t[0],r=t[4],s=t[8],o=t[1],a=t[5],c=t[9],l=t[2],h=t[6],d=t[10],f=n+a+d;if(f>0){const p=.5/Math.sqrt(f+1);this._w=.25/p,this._x=(h-c)*p,this._y=(s-l)*p,this._z=(o-r)*p}else if(n>a&&n>d){const p=2*Math.sqrt(1+n-a-d);this._w=(h-c)/p,this._x=.25*p,this._y=(r+o)/p,this._z=(s+l)/p}else if(a>d){const p=2*Math.sqrt(1+a-n-d);this._w=(s-l)/p,this._x=(r+o)/p,this._y=.25*p,this._z=(c+h)/p}else{const p=2*Math.sqrt(1+d-n-a);this._w=(o-r)/p,this._x=(s+l)/p,this._y=(c+h)/p,this._z=.25*p}return this._onChangeCallback(),this}setFromUnitVectors(e,t){let n=e.dot(t)+1;return n<1e-8?(n=0,Math.abs(e.x)>Math.abs(e.z)?(this._x=-e.y,this._y=e.x,this._z=0,this._w=n):(this._x=0,this._y=-e.z,this._z=e.y,this._w=n)):(this._x=e.y*t.z-e.z*t.y,this._y=e.z*t.x-e.x*t.z,this._z=e.x*t.y-e.y*t.x,this._w=n),this.normalize()}angleTo(e){return 2*Math.acos(Math.abs(ot(this.dot(e),-1,1)))}rotateTowards(e,t){const n=this.angleTo(e);if(n===0)return this;const r=Math.min(1,t/n);return this.slerp(e,r),this}identity(){return this.set(0,0,0,1)}invert(){return this.conjugate()}conjugate(){return this._x*=-1,this._y*=-1,this._z*=-1,this._onChangeCallback(),this}dot(e){return this._x*e._x+this._y*e._y+this._z*e._z+this._w*e._w}lengthSq(){return this._x*this._x+this._y*this._y+this._z*this._z+this._w*this._w}length(){return Math.sqrt(this._x*this._x+this._y*this._y+this._z*this._z+this._w*this._w)}normalize(){let e=this.length();return e===0?(this._x=0,this._y=0,this._z=0,this._w=1):(e=1/e,this._x=this._x*e,this._y=this._y*e,this._z=this._z*e,this._w=this._w*e),this._onChangeCallback(),this}multiply(e){return this.multiplyQuaternions(this,e)}premultiply(e){return this.multiplyQuaternions(e,this)}multiplyQuaternions(e,t){const n=e._x,r=e._y,s=e._z,o=e._w,a=t._x,c=t._y,l=t._z,h=t._w;return this._x=n*h+o*a+r*l-s*c,this._y=r*h+o*c+s*a-n*l,this._z=s*h+o*l+n*c-r*a,this._w=o*h-n*a-r*c-s*l,this._onChangeCallback(),this}slerp(e,t){let n=e._x,r=e._y,s=e._z,o=e._w,a=this.dot(e);a<0&&(n=-n,r=-r,s=-s,o=-o,a=-a);let c=1-t;if(a<.9995){const l=Math.acos(a),h=Math.sin(l);c=Math.sin(c*l)/h,t=Math.sin(t*l)/h,this._x=this._x*c+n*t,this._y=this._y*c+r*t,this._z=this._z*c+s*t,this._w=this._w*c+o*t,this._onChangeCallback()}else this._x=this._x*c+n*t,this._y=this._y*c+r*t,this._z=this._z*c+s*t,this._w=this._w*c+o*t,this.normalize();return this}slerpQuaternions(e,t,n){return this.copy(e).slerp(t,n)}random(){const e=2*Math.PI*Math.random(),t=2*Math.PI*Math.random(),n=Math.random(),r=Math.sqrt(1-n),s=Math.sqrt(n);return this.set(r*Math.sin(e),r*Math.cos(e),s*Math.sin(t),s*Math.cos(t))}equals(e){return e._x===this._x&&e._y===this._y&&e._z===this._z&&e._w===this._w}fromArray(e,t=0){return this._x=e[t],this._y=e[t+1],this._z=e[t+2],this._w=e[t+3],this._onChangeCallback(),this}toArray(e=[],t=0){return e[t]=this._x,e[t+1]=this._y,e[t+2]=this._z,e[t+3]=this._w,e}fromBufferAttribute(e,t){return this._x=e.getX(t),this._y=e.getY(t),this._z=e.getZ(t),this._w=e.getW(t),this._onChangeCallback(),this}toJSON(){return this.toArray()}_onChange(e){return this._onChangeCallback=e,this}_onChangeCallback(){}*[Symbol.iterator](){yield this._x,yield this._y,yield this._z,yield this._w}}class X{static{this.prototype.isVector3=!0}constructor(e=0,t=0,n=0){this.x=e,this.y=t,this.z=n}set(e,t,n){return n===void 0&&(n=this.z),this.x=e,this.y=t,this.z=n,this}setScalar(e){return this.x=e,this.y=e,this.z=e,this}setX(e){return this.x=e,this}setY(e){return this.y=e,this}setZ(e){return this.z=e,this}setComponent(e,t){switch(e){case 0:this.x=t;break;case 1:this.y=t;break;case 2:this.z=t;break;default:throw new Error("THREE.Vector3: index is out of range: "+e)}return this}getComponent(e){switch(e){case 0:return this.x;case 1:return this.y;case 2:return this.z;default:throw new Error("THREE.Vector3: index is out of range: "+e)}}clone(){return new this.constructor(this.x,this.y,this.z)}copy(e){return this.x=e.x,this.y=e.y,this.z=e.z,this}add(e){return this.x+=e.x,this.y+=e.y,this.z+=e.z,this}addScalar(e){return this.x+=e,this.y+=e,this.z+=e,this}addVectors(e,t){return this.x=e.x+t.x,this.y=e.y+t.y,this.z=e.z+t.z,this}addScaledVector(e,t){return this.x+=e.x*t,this.y+=e.y*t,this.z+=e.z*t,this}sub(e){return this.x-=e.x,this.y-=e.y,this.z-=e.z,this}subScalar(e){return this.x-=e,this.y-=e,this.z-=e,this}subVectors(e,t){return this.x=e.x-t.x,this.y=e.y-t.y,this.z=e.z-t.z,this}multiply(e){return this.x*=e.x,this.y*=e.y,this.z*=e.z,this}multiplyScalar(e){return this.x*=e,this.y*=e,this.z*=e,this}multiplyVectors(e,t){return this.x=e.x*t.x,this.y=e.y*t.y,this.z=e.z*t.z,this}applyEuler(e){return this.applyQuaternion(Jp.setFromEuler(e))}applyAxisAngle(e,t){return this.applyQuaternion(Jp.setFromAxisAngle(e,t))}applyMatrix3(e){const t=this.x,n=this.y,r=this.z,s=e.elements;return this.x=s[0]*t+s[3]*n+s[6]*r,this.y=s[1]*t+s[4]*n+s[7]*r,this.z=s[2]*t+s[5]*n+s[8]*r,this}applyNormalMatrix(e){return this.applyMatrix3(e).normalize()}applyMatrix4(e){const t=this.x,n=this.y,r=this.z,s=e.elements,o=1/(s[3]*t+s[7]*n+s[11]*r+s[15]);return this.x=(s[0]*t+s[4]*n+s[8]*r+s[12])*o,this.y=(s[1]*t+s[5]*n+s[9]*r+s[13])*o,this.z=(s[2]*t+s[6]*n+s[10]*r+s[14])*o,this}applyQuaternion(e){const t=this.x,n=this.y,r=this.z,s=e.x,o=e.y,a=e.z,c=e.w,l=2*(o*r-a*n),h=2*(a*t-s*r),d=2*(s*n-o*t);return this.x=t+c*l+o*d-a*h,this.y=n+c*h+a*l-s*d,this.z=r+c*d+s*h-o*l,this}project(e){return this.applyMatrix4(e.matrixWorldInverse).applyMatrix4(e.projectionMatrix)}unproject(e){return this.applyMatrix4(e.projectionMatrixInverse).applyMatrix4(e.matrixWorld)}transformDirection(e){const t=this.x,n=this.y,r=this.z,s=e.elements;return this.x=s[0]*t+s[4]*n+s[8]*r,this.y=s[1]*t+s[5]*n+s[9]*r,this.z=s[2]*t+s[6]*n+s[10]*r,this.normalize()}divide(e){return this.x/=e.x,this.y/=e.y,this.z/=e.z,this}divideScalar(e){return this.multiplyScalar(1/e)}min(e){return this.x=Math.min(this.x,e.x),this.y=Math.min(this.y,e.y),this.z=Math.min(this.z,e.z),this}max(e){return this.x=Math.max(this.x,e.x),this.y=Math.max(this.y,e.y),this.z=Math.max(this.z,e.z),this}clamp(e,t){return this.x=ot(this.x,e.x,t.x),this.y=ot(this.y,e.y,t.y),this.z=ot(this.z,e.z,t.z),this}clampScalar(e,t){return this.x=ot(this.x,e,t),this.y=ot(this.y,e,t),this.z=ot(this.z,e,t),this}clampLength(e,t){const n=this.length();return this.divideScalar(n||1).multiplyScalar(ot(n,e,t))}floor(){return this.x=Math.floor(this.x),this.y=Math.floor(this.y),this.z=Math.floor(this.z),this}ceil(){return this.x=Math.ceil(this.x),this.y=Math.ceil(this.y),this.z=Math.ceil(this.z),this}round(){return this.x=Math.round(this.x),this.y=Math.round(this.y),this.z=Math.round(this.z),this}roundToZero(){return this.x=Math.trunc(this.x),this.y=Math.trunc(this.y),this.z=Math.trunc(this.z),this}negate(){return this.x=-this.x,this.y=-this.y,this.z=-this.z,this}dot(e){return this.x*e.x+this.y*e.y+this.z*e.z}lengthSq(){return this.x*this.x+this.y*this.y+this.z*this.z}length(){return Math.sqrt(this.x*this.x+this.y*this.y+this.z*this.z)}manhattanLength(){return Math.abs(this.x)+Math.abs(this.y)+Math.abs(this.z)}normalize(){return this.divideScalar(this.length()||1)}setLength(e){return this.normalize().multiplyScalar(e)}lerp(e,t){return this.x+=(e.x-this.x)*t,this.y+=(e.y-this.y)*t,this.z+=(e.z-this.z)*t,this}lerpVectors(e,t,n){return this.x=e.x+(t.x-e.x)*n,this.y=e.y+(t.y-e.y)*n,this.z=e.z+(t.z-e.z)*n,this}cross(e){return this.crossVectors(this,e)}crossVectors(e,t){const n=e.x,r=e.y,s=e.z,o=t.x,a=t.y,c=t.z;return this.x=r*c-s*a,this.y=s*o-n*c,this.z=n*a-r*o,this}projectOnVector(e){const t=e.lengthSq();if(t===0)return this.set(0,0,0);const n=e.dot(this)/t;return this.copy(e).multiplyScalar(n)}projectOnPlane(e){return vu.copy(this).projectOnVector(e),this.sub(vu)}reflect(e){return this.sub(vu.copy(e).multiplyScalar(2*this.dot(e)))}angleTo(e){const t=Math.sqrt(this.lengthSq()*e.lengthSq());if(t===0)return Math.PI/2;const n=this.dot(e)/t;return Math.acos(ot(n,-1,1))}distanceTo(e){return Math.sqrt(this.distanceToSquared(e))}distanceToSquared(e){const t=this.x-e.x,n=this.y-e.y,r=this.z-e.z;return t*t+n*n+r*r}manhattanDistanceTo(e){return Math.abs(this.x-e.x)+Math.abs(this.y-e.y)+Math.abs(this.z-e.z)}setFromSpherical(e){return this.setFromSphericalCoords(e.radius,e.phi,e.theta)}setFromSphericalCoords(e,t,n){const r=Math.sin(t)*e;return this.x=r*Math.sin(n),this.y=Math.cos(t)*e,this.z=r*Math.cos(n),this}setFromCylindrical(e){return this.setFromCylindricalCoords(e.radius,e.theta,e.y)}setFromCylindricalCoords(e,t,n){return this.x=e*Math.sin(t),this.y=n,this.z=e*Math.cos(t),this}setFromMatrixPosition(e){const t=e.elements;return this.x=t[12],this.y=t[13],this.z=t[14],this}setFromMatrixScale(e){const t=this.setFromMatrixColumn(e,0).length(),n=this.setFromMatrixColumn(e,1).length(),r=this.setFromMatrixColumn(e,2).length();return this.x=t,this.y=n,this.z=r,this}setFromMatrixColumn(e,t){return this.fromArray(e.elements,t*4)}setFromMatrix3Column(e,t){return this.fromArray(e.elements,t*3)}setFromEuler(e){return this.x=e._x,this.y=e._y,this.z=e._z,this}setFromColor(e){return this.x=e.r,this.y=e.g,this.z=e.b,this}equals(e){return e.x===this.x&&e.y===this.y&&e.z===this.z}fromArray(e,t=0){return this.x=e[t],this.y=e[t+1],this.z=e[t+2],this}toArray(e=[],t=0){return e[t]=this.x,e[t+1]=this.y,e[t+2]=this.z,e}fromBufferAttribute(e,t){return this.x=e.getX(t),this.y=e.getY(t),this.z=e.getZ(t),this}random(){return this.x=Math.random(),this.y=Math.random(),this.z=Math.random(),this}randomDirection(){const e=Math.random()*Math.PI*2,t=Math.random()*2-1,n=Math.sqrt(1-t*t);return this.x=n*Math.cos(e),this.y=t,this.z=n*Math.sin(e),this}*[Symbol.iterator](){yield this.x,yield this.y,yield this.z}}const vu=new X,Jp=new Fn;class at{static{this.prototype.isMatrix3=!0}constructor(e,t,n,r,s,o,a,c,l){this.elements=[1,0,0,0,1,0,0,0,1],e!==void 0&&this.set(e,t,n,r,s,o,a,c,l)}set(e,t,n,r,s,o,a,c,l){const h=this.elements;return h[0]=e,h[1]=r,h[2]=a,h[3]=t,h[4]=s,h[5]=c,h[6]=n,h[7]=o,h[8]=l,this}identity(){return this.set(1,0,0,0,1,0,0,0,1),this}copy(e){const t=this.elements,n=e.elements;return t[0]=n[0],t[1]=n[1],t[2]=n[2],t[3]=n[3],t[4]=n[4],t[5]=n[5],t[6]=n[6],t[7]=n[7],t[8]=n[8],this}extractBasis(e,t,n){return e.setFromMatrix3Column(this,0),t.setFromMatrix3Column(this,1),n.setFromMatrix3Column(this,2),this}setFromMatrix4(e){const t=e.elements;return this.set(t[0],t[4],t[8],t[1],t[5],t[9],t[2],t[6],t[10]),this}multiply(e){return this.multiplyMatrices(this,e)}premultiply(e){return this.multiplyMatrices(e,this)}multiplyMatrices(e,t){const n=e.elements,r=t.elements,s=this.elements,o=n[0],a=n[3],c=n[6],l=n[1],h=n[4],d=n[7],f=n[2],p=n[5],_=n[8],b=r[0],g=r[3],v=r[6],S=r[1],M=r[4],E=r[7],C=r[2],A=r[5],m=r[8];return s[0]=o*b+a*S+c*C,s[3]=o*g+a*M+c*A,s[6]=o*v+a*E+c*m,s[1]=l*b+h*S+d*C,s[4]=l*g+h*M+d*A,s[7]=l*v+h*E+d*m,s[2]=f*b+p*S+_*C,s[5]=f*g+p*M+_*A,s[8]=f*v+p*E+_*m,this}multiplyScalar(e){const t=this.elements;return t[0]*=e,t[3]*=e,t[6]*=e,t[1]*=e,t[4]*=e,t[7]*=e,t[2]*=e,t[5]*=e,t[8]*=e,this}determinant(){const e=this.elements,t=e[0],n=e[1],r=e[2],s=e[3],o=e[4],a=e[5],c=e[6],l=e[7],h=e[8];return t*o*h-t*a*l-n*s*h+n*a*c+r*s*l-r*o*c}invert(){const e=this.elements,t=e[0],n=e[1],r=e[2],s=e[3],o=e[4],a=e[5],c=e[6],l=e[7],h=e[8],d=h*o-a*l,f=a*c-h*s,p=l*s-o*c,_=t*d+n*f+r*p;if(_===0)return this.set(0,0,0,0,0,0,0,0,0);const b=1/_;return e[0]=d*b,e[1]=(r*l-h*n)*b,e[2]=(a*n-r*o)*b,e[3]=f*b,e[4]=(h*t-r*c)*b,e[5]=(r*s-a*t)*b,e[6]=p*b,e[7]=(n*c-l*t)*b,e[8]=(o*t-n*s)*b,this}transpose(){let e;const t=this.elements;return e=t[1],t[1]=t[3],t[3]=e,e=t[2],t[2]=t[6],t[6]=e,e=t[5],t[5]=t[7],t[7]=e,this}getNormalMatrix(e){return this.setFromMatrix4(e).invert().transpose()}transposeIntoArray(e){const t=this.elements;return e[0]=t[0],e[1]=t[3],e[2]=t[6],e[3]=t[1],e[4]=t[4],e[5]=t[7],e[6]=t[2],e[7]=t[5],e[8]=t[8],this}setUvTransform(e,t,n,r,s,o,a){const c=Math.cos(s),l=Math.sin(s);return this.set(n*c,n*l,-n*(c*o+l*a)+o+e,-r*l,r*c,-r*(-l*o+c*a)+a+t,0,0,1),this}scale(e,t){return Il("Matrix3: .scale() is deprecated. Use .makeScale() instead."),this.premultiply(xu.makeScale(e,t)),this}rotate(e){return Il("Matrix3: .rotate() is deprecated. Use .makeRotation() instead."),this.premultiply(xu.makeRotation(-e)),this}translate(e,t){return Il("Matrix3: .translate() is deprecated. Use .makeTranslation() instead."),this.premultiply(xu.makeTranslation(e,t)),this}makeTranslation(e,t){return e.isVector2?this.set(1,0,e.x,0,1,e.y,0,0,1):this.set(1,0,e,0,1,t,0,0,1),this}makeRotation(e){const t=Math.cos(e),n=Math.sin(e);return this.set(t,-n,0,n,t,0,0,0,1),this}makeScale(e,t){return this.set(e,0,0,0,t,0,0,0,1),this}equals(e){const t=this.elements,n=e.elements;for(let r=0;r<9;r++)if(t[r]!==n[r])return!1;return!0}fromArray(e,t=0){for(let n=0;n<9;n++)this.elements[n]=e[n+t];return this}toArray(e=[],t=0){const n=this.elements;return e[t]=n[0],e[t+1]=n[1],e[t+2]=n[2],e[t+3]=n[3],e[t+4]=n[4],e[t+5]=n[5],e[t+6]=n[6],e[t+7]=n[7],e[t+8]=n[8],e}clone(){return new this.constructor().fromArray(this.elements)}}const xu=new at,Qp=new at().set(.4123908,.3575843,.1804808,.212639,.7151687,.0721923,.0193308,.1191948,.9505322),em=new at().set(3.2409699,-1.5373832,-.4986108,-.9692436,1.8759675,.0415551,.0556301,-.203977,1.0569715);function BS(){const i={enabled:!0,workingColorSpace:Zl,spaces:{},convert:function(r,s,o){return this.enabled===!1||s===o||!s||!o||(this.spaces[s].transfer===Ot&&(r.r=Tr(r.r),r.g=Tr(r.g),r.b=Tr(r.b)),this.spaces[s].primaries!==this.spaces[o].primaries&&(r.applyMatrix3(this.spaces[s].toXYZ),r.applyMatrix3(this.spaces[o].fromXYZ)),this.spaces[o].transfer===Ot&&(r.r=fo(r.r),r.g=fo(r.g),r.b=fo(r.b))),r},workingToColorSpace:function(r,s){return this.convert(r,this.workingColorSpace,s)},colorSpaceToWorking:function(r,s){return this.convert(r,s,this.workingColorSpace)},getPrimaries:function(r){return this.spaces[r].primaries},getTransfer:function(r){return r===qr?jl:this.spaces[r].transfer},getToneMappingMode:function(r){return this.spaces[r].outputColorSpaceConfig.toneMappingMode||"standard"},getLuminanceCoefficients:function(r,s=this.workingColorSpace){return r.fromArray(this.spaces[s].luminanceCoefficients)},define:function(r){Object.assign(this.spaces,r)},_getMatrix:function(r,s,o){return r.copy(this.spaces[o].fromXYZ).multiply(this.spaces[s].toXYZ)},_getDrawingBufferColorSpace:function(r){return this.spaces[r].outputColorSpaceConfig.drawingBufferColorSpace},_getUnpackColorSpace:function(r=this.workingColorSpace){return this.spaces[r].workingColorSpaceConfig.unpackColorSpace}},e=[.64,.33,.3,.6,.15,.06],t=[.2126,.7152,.0722],n=[.3127,.329];return i.define({[Zl]:{primaries:e,whitePoint:n,transfer:jl,toXYZ:Qp,fromXYZ:em,luminanceCoefficients:t,workingColorSpaceConfig:{unpackColorSpace:Ti},outputColorSpaceConfig:{drawingBufferColorSpace:Ti}},[Ti]:{primaries:e,whitePoint:n,transfer:Ot,toXYZ:Qp,fromXYZ:em,luminanceCoefficients:t,outputColorSpaceConfig:{drawingBufferColorSpace:Ti}}}),i}const xt=BS();function Tr(i){return i<.04045?i*.0773993808:Math.pow(i*.9478672986+.0521327014,2.4)}function fo(i){return i<.0031308?i*12.92:1.055*Math.pow(i,.41666)-.055}let ks;class zS{static getDataURL(e,t="image/png"){if(/^data:/i.test(e.src)||typeof HTMLCanvasElement>"u")return e.src;let n;if(e instanceof HTMLCanvasElement)n=e;else{ks===void 0&&(ks=Jl("canvas")),ks.width=e.width,ks.height=e.height;const r=ks.getContext("2d");e instanceof ImageData?r.putImageData(e,0,0):r.drawImage(e,0,0,e.width,e.height),n=ks}return n.toDataURL(t)}static sRGBToLinear(e){if(typeof HTMLImageElement<"u"&&e instanceof HTMLImageElement||typeof HTMLCanvasElement<"u"&&e instanceof HTMLCanvasElement||typeof ImageBitmap<"u"&&e instanceof ImageBitmap){const t=Jl("canvas");t.width=e.width,t.height=e.height;const n=t.getContext("2d");n.drawImage(e,0,0,e.width,e.height);const r=n.getImageData(0,0,e.width,e.height),s=r.data;for(let o=0;o<s.length;o++)s[o]=Tr(s[o]/255)*255;return n.putImageData(r,0,0),t}else if(e.data){const t=e.data.slice(0);for(let n=0;n<t.length;n++)t instanceof Uint8Array||t instanceof Uint8ClampedArray?t[n]=Math.floor(Tr(t[n]/255)*255):t[n]=Tr(t[n]);return{data:t,width:e.width,height:e.height}}else return Qe("ImageUtils.sRGBToLinear(): Unsupported image type. No color space conversion applied."),e}}let HS=0;class Wf{constructor(e=null){this.isTextureSource=!0,Object.defineProperty(this,"id",{value:HS++}),this.uuid=ts(),this.data=e,this.dataReady=!0,this.version=0}getSize(e){const t=this.data;return typeof HTMLVideoElement<"u"&&t instanceof HTMLVideoElement?e.set(t.videoWidth,t.videoHeight,0):typeof VideoFrame<"u"&&t instanceof VideoFrame?e.set(t.displayWidth,t.displayHeight,0):t!==null?e.set(t.width||0,t.height||0,t.depth||0):e.set(0,0,0),e}set needsUpdate(e){e===!0&&this.version++}toJSON(e){const t=e===void 0||typeof e=="string";if(!t&&e.images[this.uuid]!==void 0)return e.images[this.uuid];const n={uuid:this.uuid,url:""},r=this.data;if(r!==null){let s;if(Array.isArray(r)){s=[];for(let o=0,a=r.length;o<a;o++)r[o].isDataTexture?s.push(yu(r[o].image)):s.push(yu(r[o]))}else s=yu(r);n.url=s}return t||(e.images[this.uuid]=n),n}}function yu(i){return typeof HTMLImageElement<"u"&&i instanceof HTMLImageElement||typeof HTMLCanvasElement<"u"&&i instanceof HTMLCanvasElement||typeof ImageBitmap<"u"&&i instanceof ImageBitmap?zS.getDataURL(i):i.data?{data:Array.from(i.data),width:i.width,height:i.height,type:i.data.constructor.name}:(Qe("Texture: Unable to serialize Texture."),{})}let GS=0;const Su=new X;class ni extends es{constructor(e=ni.DEFAULT_IMAGE,t=ni.DEFAULT_MAPPING,n=Mr,r=Mr,s=li,o=Yr,a=rr,c=vi,l=ni.DEFAULT_ANISOTROPY,h=qr){super(),this.isTexture=!0,Object.defineProperty(this,"id",{value:GS++}),this.uuid=ts(),this.name="",this.source=new Wf(e),this.mipmaps=[],this.mapping=t,this.channel=0,this.wrapS=n,this.wrapT=r,this.magFilter=s,this.minFilter=o,this.anisotropy=l,this.format=a,this.internalFormat=null,this.type=c,this.offset=new nt(0,0),this.repeat=new nt(1,1),this.center=new nt(0,0),this.rotation=0,this.matrixAutoUpdate=!0,this.matrix=new at,this.generateMipmaps=!0,this.mipmapsAutoUpdate=!0,this.premultiplyAlpha=!1,this.flipY=!0,this.unpackAlignment=4,this.colorSpace=h,this.userData={},this.updateRanges=[],this.version=0,this.onUpdate=null,this.renderTarget=null,this.isRenderTargetTexture=!1,this.isArrayTexture=!!(e&&e.depth&&e.depth>1),this.pmremVersion=0,this.isPMREMTexture=!1,this.normalized=!1}get width(){return this.source.getSize(Su).x}get height(){return this.source.getSize(Su).y}get depth(){return this.source.getSize(Su).z}get image(){return this.source.data}set image(e){this.source.data=e}updateMatrix(){this.matrix.setUvTransform(this.offset.x,this.offset.y,this.repeat.x,this.repeat.y,this.rotation,this.center.x,this.center.y)}addUpdateRange(e,t){this.updateRanges.push({start:e,count:t})}clearUpdateRanges(){this.updateRanges.length=0}clone(){return new this.constructor().copy(this)}copy(e){return this.name=e.name,this.source=e.source,this.mipmaps=e.mipmaps.slice(0),this.mapping=e.mapping,this.channel=e.channel,this.wrapS=e.wrapS,this.wrapT=e.wrapT,this.magFilter=e.magFilter,this.minFilter=e.minFilter,this.anisotropy=e.anisotropy,this.format=e.format,this.internalFormat=e.internalFormat,this.type=e.type,this.normalized=e.normalized,this.offset.copy(e.offset),this.repeat.copy(e.repeat),this.center.copy(e.center),this.rotation=e.rotation,this.matrixAutoUpdate=e.matrixAutoUpdate,this.matrix.copy(e.matrix),this.generateMipmaps=e.generateMipmaps,this.mipmapsAutoUpdate=e.mipmapsAutoUpdate,this.premultiplyAlpha=e.premultiplyAlpha,this.flipY=e.flipY,this.unpackAlignment=e.unpackAlignment,this.colorSpace=e.colorSpace,this.renderTarget=e.renderTarget,this.isRenderTargetTexture=e.isRenderTargetTexture,this.isPMREMTexture=e.isPMREMTexture,this.isArrayTexture=e.isArrayTexture,this.userData=JSON.parse(JSON.stringify(e.userData)),this.needsUpdate=!0,this}setValues(e){for(const t in e){const n=e[t];if(n===void 0){Qe(`Texture.setValues(): parameter '${t}' has value of undefined.`);continue}const r=this[t];if(r===void 0){Qe(`Texture.setValues(): property '${t}' does not exist.`);continue}r&&n&&r.isVector2&&n.isVector2||r&&n&&r.isVector3&&n.isVector3||r&&n&&r.isMatrix3&&n.isMatrix3?r.copy(n):this[t]=n}}toJSON(e){const t=e===void 0||typeof e=="string";if(!t&&e.textures[this.uuid]!==void 0)return e.textures[this.uuid];const n={metadata:{version:4.7,type:"Texture",generator:"Texture.toJSON"},uuid:this.uuid,name:this.name,image:this.source.toJSON(e).uuid,mapping:this.mapping,channel:this.channel,repeat:[this.repeat.x,this.repeat.y],offset:[this.offset.x,this.offset.y],center:[this.center.x,this.center.y],rotation:this.rotation,wrap:[this.wrapS,this.wrapT],format:this.format,internalFormat:this.internalFormat,type:this.type,normalized:this.normalized,colorSpace:this.colorSpace,minFilter:this.minFilter,magFilter:this.magFilter,anisotropy:this.anisotropy,flipY:this.flipY,generateMipmaps:this.generateMipmaps,mipmapsAutoUpdate:this.mipmapsAutoUpdate,premultiplyAlpha:this.premultiplyAlpha,unpackAlignment:this.unpackAlignment};return Object.keys(this.userData).length>0&&(n.userData=this.userData),t||(e.textures[this.uuid]=n),n}dispose(){this.dispatchEvent({type:"dispose"})}transformUv(e){if(this.mapping!==K_)return e;if(e.applyMatrix3(this.matrix),e.x<0||e.x>1)switch(this.wrapS){case Ah:e.x=e.x-Math.floor(e.x);break;case Mr:e.x=e.x<0?0:1;break;case Rh:Math.abs(Math.floor(e.x)%2)===1?e.x=Math.ceil(e.x)-e.x:e.x=e.x-Math.floor(e.x);break}if(e.y<0||e.y>1)switch(this.wrapT){case Ah:e.y=e.y-Math.floor(e.y);break;case Mr:e.y=e.y<0?0:1;break;case Rh:Math.abs(Math.floor(e.y)%2)===1?e.y=Math.ceil(e.y)-e.y:e.y=e.y-Math.floor(e.y);break}return this.flipY&&(e.y=1-e.y),e}set needsUpdate(e){e===!0&&(this.version++,this.source.needsUpdate=!0)}set needsPMREMUpdate(e){e===!0&&this.pmremVersion++}}ni.DEFAULT_IMAGE=null;ni.DEFAULT_MAPPING=K_;ni.DEFAULT_ANISOTROPY=1;class Wt{static{this.prototype.isVector4=!0}constructor(e=0,t=0,n=0,r=1){this.x=e,this.y=t,this.z=n,this.w=r}get width(){return this.z}set width(e){this.z=e}get height(){return this.w}set height(e){this.w=e}set(e,t,n,r){return this.x=e,this.y=t,this.z=n,this.w=r,this}setScalar(e){return this.x=e,this.y=e,this.z=e,this.w=e,this}setX(e){return this.x=e,this}setY(e){return this.y=e,this}setZ(e){return this.z=e,this}setW(e){return this.w=e,this}setComponent(e,t){switch(e){case 0:this.x=t;break;case 1:this.y=t;break;case 2:this.z=t;break;case 3:this.w=t;break;default:throw new Error("THREE.Vector4: index is out of range: "+e)}return this}getComponent(e){switch(e){case 0:return this.x;case 1:return this.y;case 2:return this.z;case 3:return this.w;default:throw new Error("THREE.Vector4: index is out of range: "+e)}}clone(){return new this.constructor(this.x,this.y,this.z,this.w)}copy(e){return this.x=e.x,this.y=e.y,this.z=e.z,this.w=e.w!==void 0?e.w:1,this}add(e){return this.x+=e.x,this.y+=e.y,this.z+=e.z,this.w+=e.w,this}addScalar(e){return this.x+=e,this.y+=e,this.z+=e,this.w+=e,this}addVectors(e,t){return this.x=e.x+t.x,this.y=e.y+t.y,this.z=e.z+t.z,this.w=e.w+t.w,this}addScaledVector(e,t){return this.x+=e.x*t,this.y+=e.y*t,this.z+=e.z*t,this.w+=e.w*t,this}sub(e){return this.x-=e.x,this.y-=e.y,this.z-=e.z,this.w-=e.w,this}subScalar(e){return this.x-=e,this.y-=e,this.z-=e,this.w-=e,this}subVectors(e,t){return this.x=e.x-t.x,this.y=e.y-t.y,this.z=e.z-t.z,this.w=e.w-t.w,this}multiply(e){return this.x*=e.x,this.y*=e.y,this.z*=e.z,this.w*=e.w,this}multiplyScalar(e){return this.x*=e,this.y*=e,this.z*=e,this.w*=e,this}applyMatrix4(e){const t=this.x,n=this.y,r=this.z,s=this.w,o=e.elements;return this.x=o[0]*t+o[4]*n+o[8]*r+o[12]*s,this.y=o[1]*t+o[5]*n+o[9]*r+o[13]*s,this.z=o[2]*t+o[6]*n+o[10]*r+o[14]*s,this.w=o[3]*t+o[7]*n+o[11]*r+o[15]*s,this}divide(e){return this.x/=e.x,this.y/=e.y,this.z/=e.z,this.w/=e.w,this}divideScalar(e){return this.multiplyScalar(1/e)}setAxisAngleFromQuaternion(e){this.w=2*Math.acos(e.w);const t=Math.sqrt(1-e.w*e.w);return t<1e-4?(this.x=1,this.y=0,this.z=0):(this.x=e.x/t,this.y=e.y/t,this.z=e.z/t),this}setAxisAngleFromRotationMatrix(e){let t,n,r,s;const c=e.elements,l=c[0],h=c[4],d=c[8],f=c[1],p=c[5],_=c[9],b=c[2],g=c[6],v=c[10];if(Math.abs(h-f)<.01&&Math.abs(d-b)<.01&&Math.abs(_-g)<.01){if(Math.abs(h+f)<.1&&Math.abs(d+b)<.1&&Math.abs(_+g)<.1&&Math.abs(l+p+v-3)<.1)return this.set(1,0,0,0),this;t=Math.PI;const M=(l+1)/2,E=(p+1)/2,C=(v+1)/2,A=(h+f)/4,m=(d+b)/4,T=(_+g)/4;return M>E&&M>C?M<.01?(n=0,r=.707106781,s=.707106781):(n=Math.sqrt(M),r=A/n,s=m/n):E>C?E<.01?(n=.707106781,r=0,s=.707106781):(r=Math.sqrt(E),n=A/r,s=T/r):C<.01?(n=.707106781,r=.707106781,s=0):(s=Math.sqrt(C),n=m/s,r=T/s),this.set(n,r,s,t),this}let S=Math.sqrt((g-_)*(g-_)+(d-b)*(d-b)+(f-h)*(f-h));return Math.abs(S)<.001&&(S=1),this.x=(g-_)/S,this.y=(d-b)/S,this.z=(f-h)/S,this.w=Math.acos((l+p+v-1)/2),this}setFromMatrixPosition(e){const t=e.elements;return this.x=t[12],this.y=t[13],this.z=t[14],this.w=t[15],this}min(e){return this.x=Math.min(this.x,e.x),this.y=Math.min(this.y,e.y),this.z=Math.min(this.z,e.z),this.w=Math.min(this.w,e.w),this}max(e){return this.x=Math.max(this.x,e.x),this.y=Math.max(this.y,e.y),this.z=Math.max(this.z,e.z),this.w=Math.max(this.w,e.w),this}clamp(e,t){return this.x=ot(this.x,e.x,t.x),this.y=ot(this.y,e.y,t.y),this.z=ot(this.z,e.z,t.z),this.w=ot(this.w,e.w,t.w),this}clampScalar(e,t){return this.x=ot(this.x,e,t),this.y=ot(this.y,e,t),this.z=ot(this.z,e,t),this.w=ot(this.w,e,t),this}clampLength(e,t){const n=this.length();return this.divideScalar(n||1).multiplyScalar(ot(n,e,t))}floor(){return this.x=Math.floor(this.x),this.y=Math.floor(this.y),this.z=Math.floor(this.z),this.w=Math.floor(this.w),this}ceil(){return this.x=Math.ceil(this.x),this.y=Math.ceil(this.y),this.z=Math.ceil(this.z),this.w=Math.ceil(this.w),this}round(){return this.x=Math.round(this.x),this.y=Math.round(this.y),this.z=Math.round(this.z),this.w=Math.round(this.w),this}roundToZero(){return this.x=Math.trunc(this.x),this.y=Math.trunc(this.y),this.z=Math.trunc(this.z),this.w=Math.trunc(this.w),this}negate(){return this.x=-this.x,this.y=-this.y,this.z=-this.z,this.w=-this.w,this}dot(e){return this.x*e.x+this.y*e.y+this.z*e.z+this.w*e.w}lengthSq(){return this.x*this.x+this.y*this.y+this.z*this.z+this.w*this.w}length(){return Math.sqrt(this.x*this.x+this.y*this.y+this.z*this.z+this.w*this.w)}manhattanLength(){return Math.abs(this.x)+Math.abs(this.y)+Math.abs(this.z)+Math.abs(this.w)}normalize(){return this.divideScalar(this.length()||1)}setLength(e){return this.normalize().multiplyScalar(e)}lerp(e,t){return this.x+=(e.x-this.x)*t,this.y+=(e.y-this.y)*t,this.z+=(e.z-this.z)*t,this.w+=(e.w-this.w)*t,this}lerpVectors(e,t,n){return this.x=e.x+(t.x-e.x)*n,this.y=e.y+(t.y-e.y)*n,this.z=e.z+(t.z-e.z)*n,this.w=e.w+(t.w-e.w)*n,this}equals(e){return e.x===this.x&&e.y===this.y&&e.z===this.z&&e.w===this.w}fromArray(e,t=0){return this.x=e[t],this.y=e[t+1],this.z=e[t+2],this.w=e[t+3],this}toArray(e=[],t=0){return e[t]=this.x,e[t+1]=this.y,e[t+2]=this.z,e[t+3]=this.w,e}fromBufferAttribute(e,t){return this.x=e.getX(t),this.y=e.getY(t),this.z=e.getZ(t),this.w=e.getW(t),this}random(){return this.x=Math.random(),this.y=Math.random(),this.z=Math.random(),this.w=Math.random(),this}*[Symbol.iterator](){yield this.x,yield this.y,yield this.z,yield this.w}}class VS extends es{constructor(e=1,t=1,n={}){super(),n=Object.assign({generateMipmaps:!1,internalFormat:null,minFilter:li,depthBuffer:!0,stencilBuffer:!1,resolveColorBuffer:!0,resolveDepthBuffer:!0,resolveStencilBuffer:!0,storeMultisampledColorBuffer:!0,storeMultisampledDepthBuffer:!0,storeMultisampledStencilBuffer:!0,depthTexture:null,samples:0,count:1,depth:1,multiview:!1,useArrayDepthTexture:!1},n),this.isRenderTarget=!0,this.width=e,this.height=t,this.depth=n.depth,this.scissor=new Wt(0,0,e,t),this.scissorTest=!1,this.viewport=new Wt(0,0,e,t),this.textures=[];const r=n.count;for(let s=0;s<r;s++)this.textures[s]=new ni({width:e,height:t,depth:n.depth}),this.textures[s].isRenderTargetTexture=!0,this.textures[s].renderTarget=this;this._setTextureOptions(n),this.depthBuffer=n.depthBuffer,this.stencilBuffer=n.stencilBuffer,this.resolveColorBuffer=n.resolveColorBuffer,this.resolveDepthBuffer=n.resolveDepthBuffer,this.resolveStencilBuffer=n.resolveStencilBuffer,this.storeMultisampledColorBuffer=n.storeMultisampledColorBuffer,this.storeMultisampledDepthBuffer=n.storeMultisampledDepthBuffer,this.storeMultisampledStencilBuffer=n.storeMultisampledStencilBuffer,this._depthTexture=null,this.depthTexture=n.depthTexture,this.samples=n.samples,this.multiview=n.multiview,this.useArrayDepthTexture=n.useArrayDepthTexture}_setTextureOptions(e={}){const t={minFilter:li,generateMipmaps:!1,flipY:!1,internalFormat:null};e.mapping!==void 0&&(t.mapping=e.mapping),e.wrapS!==void 0&&(t.wrapS=e.wrapS),e.wrapT!==void 0&&(t.wrapT=e.wrapT),e.wrapR!==void 0&&(t.wrapR=e.wrapR),e.magFilter!==void 0&&(t.magFilter=e.magFilter),e.minFilter!==void 0&&(t.minFilter=e.minFilter),e.format!==void 0&&(t.format=e.format),e.type!==void 0&&(t.type=e.type),e.anisotropy!==void 0&&(t.anisotropy=e.anisotropy),e.colorSpace!==void 0&&(t.colorSpace=e.colorSpace),e.flipY!==void 0&&(t.flipY=e.flipY),e.generateMipmaps!==void 0&&(t.generateMipmaps=e.generateMipmaps),e.mipmapsAutoUpdate!==void 0&&(t.mipmapsAutoUpdate=e.mipmapsAutoUpdate),e.internalFormat!==void 0&&(t.internalFormat=e.internalFormat);for(let n=0;n<this.textures.length;n++)this.textures[n].setValues(t)}get texture(){return this.textures[0]}set texture(e){this.textures[0]=e}set depthTexture(e){this._depthTexture!==null&&this._depthTexture.renderTarget===this&&(this._depthTexture.renderTarget=null),e!==null&&e.renderTarget===null&&(e.renderTarget=this),this._depthTexture=e}get depthTexture(){return this._depthTexture}setSize(e,t,n=1){if(this.width!==e||this.height!==t||this.depth!==n){this.width=e,this.height=t,this.depth=n;for(let r=0,s=this.textures.length;r<s;r++)this.textures[r].image.width=e,this.textures[r].image.height=t,this.textures[r].image.depth=n,this.textures[r].isData3DTexture!==!0&&(this.textures[r].isArrayTexture=this.textures[r].image.depth>1);this.dispose()}this.viewport.set(0,0,e,t),this.scissor.set(0,0,e,t)}clone(){return new this.constructor().copy(this)}copy(e){this.width=e.width,this.height=e.height,this.depth=e.depth,this.scissor.copy(e.scissor),this.scissorTest=e.scissorTest,this.viewport.copy(e.viewport),this.textures.length=0;for(let t=0,n=e.textures.length;t<n;t++){this.textures[t]=e.textures[t].clone(),this.textures[t].isRenderTargetTexture=!0,this.textures[t].renderTarget=this;const r=Object.assign({},e.textures[t].image);this.textures[t].source=new Wf(r)}if(this.depthBuffer=e.depthBuffer,this.stencilBuffer=e.stencilBuffer,this.resolveColorBuffer=e.resolveColorBuffer,this.resolveDepthBuffer=e.resolveDepthBuffer,this.resolveStencilBuffer=e.resolveStencilBuffer,this.storeMultisampledColorBuffer=e.storeMultisampledColorBuffer,this.storeMultisampledDepthBuffer=e.storeMultisampledDepthBuffer,this.storeMultisampledStencilBuffer=e.storeMultisampledStencilBuffer,e.depthTexture!==null)if(e.depthTexture.renderTarget===e){const t=e.depthTexture.clone();t.renderTarget=null,this.depthTexture=t}else this.depthTexture=e.depthTexture;else this.depthTexture=null;return this.samples=e.samples,this.multiview=e.multiview,this.useArrayDepthTexture=e.useArrayDepthTexture,this}dispose(){this.dispatchEvent({type:"dispose"})}}class sr extends VS{constructor(e=1,t=1,n={}){super(e,t,n),this.isWebGLRenderTarget=!0}}class c0 extends ni{constructor(e=null,t=1,n=1,r=1){super(null),this.isDataArrayTexture=!0,this.image={data:e,width:t,height:n,depth:r},this.magFilter=Hn,this.minFilter=Hn,this.wrapR=Mr,this.generateMipmaps=!1,this.flipY=!1,this.unpackAlignment=1,this.layerUpdates=new Set}copy(e){return super.copy(e),this.wrapR=e.wrapR,this}addLayerUpdate(e){this.layerUpdates.add(e)}clearLayerUpdates(){this.layerUpdates.clear()}}class WS extends ni{constructor(e=null,t=1,n=1,r=1){super(null),this.isData3DTexture=!0,this.image={data:e,width:t,height:n,depth:r},this.magFilter=Hn,this.minFilter=Hn,this.wrapR=Mr,this.generateMipmaps=!1,this.flipY=!1,this.unpackAlignment=1}copy(e){return super.copy(e),this.wrapR=e.wrapR,this}}class yt{static{this.prototype.isMatrix4=!0}constructor(e,t,n,r,s,o,a,c,l,h,d,f,p,_,b,g){this.elements=[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1],e!==void 0&&this.set(e,t,n,r,s,o,a,c,l,h,d,f,p,_,b,g)}set(e,t,n,r,s,o,a,c,l,h,d,f,p,_,b,g){const v=this.elements;return v[0]=e,v[4]=t,v[8]=n,v[12]=r,v[1]=s,v[5]=o,v[9]=a,v[13]=c,v[2]=l,v[6]=h,v[10]=d,v[14]=f,v[3]=p,v[7]=_,v[11]=b,v[15]=g,this}identity(){return this.set(1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1),this}clone(){return new yt().fromArray(this.elements)}copy(e){const t=this.elements,n=e.elements;return t[0]=n[0],t[1]=n[1],t[2]=n[2],t[3]=n[3],t[4]=n[4],t[5]=n[5],t[6]=n[6],t[7]=n[7],t[8]=n[8],t[9]=n[9],t[10]=n[10],t[11]=n[11],t[12]=n[12],t[13]=n[13],t[14]=n[14],t[15]=n[15],this}copyPosition(e){const t=this.elements,n=e.elements;return t[12]=n[12],t[13]=n[13],t[14]=n[14],this}setFromMatrix3(e){const t=e.elements;return this.set(t[0],t[3],t[6],0,t[1],t[4],t[7],0,t[2],t[5],t[8],0,0,0,0,1),this}extractBasis(e,t,n){return this.determinantAffine()===0?(e.set(1,0,0),t.set(0,1,0),n.set(0,0,1),this):(e.setFromMatrixColumn(this,0),t.setFromMatrixColumn(this,1),n.setFromMatrixColumn(this,2),this)}makeBasis(e,t,n){return this.set(e.x,t.x,n.x,0,e.y,t.y,n.y,0,e.z,t.z,n.z,0,0,0,0,1),this}extractRotation(e){if(e.determinantAffine()===0)return this.identity();const t=this.elements,n=e.elements,r=1/Bs.setFromMatrixColumn(e,0).length(),s=1/Bs.setFromMatrixColumn(e,1).length(),o=1/Bs.setFromMatrixColumn(e,2).length();return t[0]=n[0]*r,t[1]=n[1]*r,t[2]=n[2]*r,t[3]=0,t[4]=n[4]*s,t[5]=n[5]*s,t[6]=n[6]*s,t[7]=0,t[8]=n[8]*o,t[9]=n[9]*o,t[10]=n[10]*o,t[11]=0,t[12]=0,t[13]=0,t[14]=0,t[15]=1,this}makeRotationFromEuler(e){const t=this.elements,n=e.x,r=e.y,s=e.z,o=Math.cos(n),a=Math.sin(n),c=Math.cos(r),l=Math.sin(r),h=Math.cos(s),d=Math.sin(s);if(e.order==="XYZ"){const f=o*h,p=o*d,_=a*h,b=a*d;t[0]=c*h,t[4]=-c*d,t[8]=l,t[1]=p+_*l,t[5]=f-b*l,t[9]=-a*c,t[2]=b-f*l,t[6]=_+p*l,t[10]=o*c}else if(e.order==="YXZ"){const f=c*h,p=c*d,_=l*h,b=l*d;t[0]=f+b*a,t[4]=_*a-p,t[8]=o*l,t[1]=o*d,t[5]=o*h,t[9]=-a,t[2]=p*a-_,t[6]=b+f*a,t[10]=o*c}else if(e.order==="ZXY"){const f=c*h,p=c*d,_=l*h,b=l*d;t[0]=f-b*a,t[4]=-o*d,t[8]=_+p*a,t[1]=p+_*a,t[5]=o*h,t[9]=b-f*a,t[2]=-o*l,t[6]=a,t[10]=o*c}else if(e.order==="ZYX"){const f=o*h,p=o*d,_=a*h,b=a*d;t[0]=c*h,t[4]=_*l-p,t[8]=f*l+b,t[1]=c*d,t[5]=b*l+f,t[9]=p*l-_,t[2]=-l,t[6]=a*c,t[10]=o*c}else if(e.order==="YZX"){const f=o*c,p=o*l,_=a*c,b=a*l;t[0]=c*h,t[4]=b-f*d,t[8]=_*d+p,t[1]=d,t[5]=o*h,t[9]=-a*h,t[2]=-l*h,t[6]=p*d+_,t[10]=f-b*d}else if(e.order==="XZY"){const f=o*c,p=o*l,_=a*c,b=a*l;t[0]=c*h,t[4]=-d,t[8]=l*h,t[1]=f*d+b,t[5]=o*h,t[9]=p*d-_,t[2]=_*d-p,t[6]=a*h,t[10]=b*d+f}return t[3]=0,t[7]=0,t[11]=0,t[12]=0,t[13]=0,t[14]=0,t[15]=1,this}makeRotationFromQuaternion(e){return this.compose(XS,e,qS)}lookAt(e,t,n){const r=this.elements;return mi.subVectors(e,t),mi.lengthSq()===0&&(mi.z=1),mi.normalize(),Or.crossVectors(n,mi),Or.lengthSq()===0&&(Math.abs(n.z)===1?mi.x+=1e-4:mi.z+=1e-4,mi.normalize(),Or.crossVectors(n,mi)),Or.normalize(),Ba.crossVectors(mi,Or),r[0]=Or.x,r[4]=Ba.x,r[8]=mi.x,r[1]=Or.y,r[5]=Ba.y,r[9]=mi.y,r[2]=Or.z,r[6]=Ba.z,r[10]=mi.z,this}multiply(e){return this.multiplyMatrices(this,e)}premultiply(e){return this.multiplyMatrices(e,this)}multiplyMatrices(e,t){const n=e.elements,r=t.elements,s=this.elements,o=n[0],a=n[4],c=n[8],l=n[12],h=n[1],d=n[5],f=n[9],p=n[13],_=n[2],b=n[6],g=n[10],v=n[14],S=n[3],M=n[7],E=n[11],C=n[15],A=r[0],m=r[4],T=r[8],O=r[12],D=r[1],F=r[5],V=r[9],J=r[13],k=r[2],q=r[6],re=r[10],$=r[14],se=r[3],ne=r[7],Z=r[11],ie=r[15];return s[0]=o*A+a*D+c*k+l*se,s[4]=o*m+a*F+c*q+l*ne,s[8]=o*T+a*V+c*re+l*Z,s[12]=o*O+a*J+c*$+l*ie,s[1]=h*A+d*D+f*k+p*se,s[5]=h*m+d*F+f*q+p*ne,s[9]=h*T+d*V+f*re+p*Z,s[13]=h*O+d*J+f*$+p*ie,s[2]=_*A+b*D+g*k+v*se,s[6]=_*m+b*F+g*q+v*ne,s[10]=_*T+b*V+g*re+v*Z,s[14]=_*O+b*J+g*$+v*ie,s[3]=S*A+M*D+E*k+C*se,s[7]=S*m+M*F+E*q+C*ne,s[11]=S*T+M*V+E*re+C*Z,s[15]=S*O+M*J+E*$+C*ie,this}multiplyScalar(e){const t=this.elements;return t[0]*=e,t[4]*=e,t[8]*=e,t[12]*=e,t[1]*=e,t[5]*=e,t[9]*=e,t[13]*=e,t[2]*=e,t[6]*=e,t[10]*=e,t[14]*=e,t[3]*=e,t[7]*=e,t[11]*=e,t[15]*=e,this}determinant(){const e=this.elements,t=e[0],n=e[4],r=e[8],s=e[12],o=e[1],a=e[5],c=e[9],l=e[13],h=e[2],d=e[6],f=e[10],p=e[14],_=e[3],b=e[7],g=e[11],v=e[15],S=c*p-l*f,M=a*p-l*d,E=a*f-c*d,C=o*p-l*h,A=o*f-c*h,m=o*d-a*h;return t*(b*S-g*M+v*E)-n*(_*S-g*C+v*A)+r*(_*M-b*C+v*m)-s*(_*E-b*A+g*m)}determinantAffine(){const e=this.elements,t=e[0],n=e[4],r=e[8],s=e[1],o=e[5],a=e[9],c=e[2],l=e[6],h=e[10];return t*(o*h-a*l)-n*(s*h-a*c)+r*(s*l-o*c)}transpose(){const e=this.elements;let t;return t=e[1],e[1]=e[4],e[4]=t,t=e[2],e[2]=e[8],e[8]=t,t=e[6],e[6]=e[9],e[9]=t,t=e[3],e[3]=e[12],e[12]=t,t=e[7],e[7]=e[13],e[13]=t,t=e[11],e[11]=e[14],e[14]=t,this}setPosition(e,t,n){const r=this.elements;return e.isVector3?(r[12]=e.x,r[13]=e.y,r[14]=e.z):(r[12]=e,r[13]=t,r[14]=n),this}invert(){const e=this.elements,t=e[0],n=e[1],r=e[2],s=e[3],o=e[4],a=e[5],c=e[6],l=e[7],h=e[8],d=e[9],f=e[10],p=e[11],_=e[12],b=e[13],g=e[14],v=e[15],S=t*a-n*o,M=t*c-r*o,E=t*l-s*o,C=n*c-r*a,A=n*l-s*a,m=r*l-s*c,T=h*b-d*_,O=h*g-f*_,D=h*v-p*_,F=d*g-f*b,V=d*v-p*b,J=f*v-p*g,k=S*J-M*V+E*F+C*D-A*O+m*T;if(k===0)return this.set(0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0);const q=1/k;return e[0]=(a*J-c*V+l*F)*q,e[1]=(r*V-n*J-s*F)*q,e[2]=(b*m-g*A+v*C)*q,e[3]=(f*A-d*m-p*C)*q,e[4]=(c*D-o*J-l*O)*q,e[5]=(t*J-r*D+s*O)*q,e[6]=(g*E-_*m-v*M)*q,e[7]=(h*m-f*E+p*M)*q,e[8]=(o*V-a*D+l*T)*q,e[9]=(n*D-t*V-s*T)*q,e[10]=(_*A-b*E+v*S)*q,e[11]=(d*E-h*A-p*S)*q,e[12]=(a*O-o*F-c*T)*q,e[13]=(t*F-n*O+r*T)*q,e[14]=(b*M-_*C-g*S)*q,e[15]=(h*C-d*M+f*S)*q,this}scale(e){const t=this.elements,n=e.x,r=e.y,s=e.z;return t[0]*=n,t[4]*=r,t[8]*=s,t[1]*=n,t[5]*=r,t[9]*=s,t[2]*=n,t[6]*=r,t[10]*=s,t[3]*=n,t[7]*=r,t[11]*=s,this}getMaxScaleOnAxis(){const e=this.elements,t=e[0]*e[0]+e[1]*e[1]+e[2]*e[2],n=e[4]*e[4]+e[5]*e[5]+e[6]*e[6],r=e[8]*e[8]+e[9]*e[9]+e[10]*e[10];return Math.sqrt(Math.max(t,n,r))}makeTranslation(e,t,n){return e.isVector3?this.set(1,0,0,e.x,0,1,0,e.y,0,0,1,e.z,0,0,0,1):this.set(1,0,0,e,0,1,0,t,0,0,1,n,0,0,0,1),this}makeRotationX(e){const t=Math.cos(e),n=Math.sin(e);return this.set(1,0,0,0,0,t,-n,0,0,n,t,0,0,0,0,1),this}makeRotationY(e){const t=Math.cos(e),n=Math.sin(e);return this.set(t,0,n,0,0,1,0,0,-n,0,t,0,0,0,0,1),this}makeRotationZ(e){const t=Math.cos(e),n=Math.sin(e);return this.set(t,-n,0,0,n,t,0,0,0,0,1,0,0,0,0,1),this}makeRotationAxis(e,t){const n=Math.cos(t),r=Math.sin(t),s=1-n,o=e.x,a=e.y,c=e.z,l=s*o,h=s*a;return this.set(l*o+n,l*a-r*c,l*c+r*a,0,l*a+r*c,h*a+n,h*c-r*o,0,l*c-r*a,h*c+r*o,s*c*c+n,0,0,0,0,1),this}makeScale(e,t,n){return this.set(e,0,0,0,0,t,0,0,0,0,n,0,0,0,0,1),this}makeShear(e,t,n,r,s,o){return this.set(1,n,s,0,e,1,o,0,t,r,1,0,0,0,0,1),this}compose(e,t,n){const r=this.elements,s=t._x,o=t._y,a=t._z,c=t._w,l=s+s,h=o+o,d=a+a,f=s*l,p=s*h,_=s*d,b=o*h,g=o*d,v=a*d,S=c*l,M=c*h,E=c*d,C=n.x,A=n.y,m=n.z;return r[0]=(1-(b+v))*C,r[1]=(p+E)*C,r[2]=(_-M)*C,r[3]=0,r[4]=(p-E)*A,r[5]=(1-(f+v))*A,r[6]=(g+S)*A,r[7]=0,r[8]=(_+M)*m,r[9]=(g-S)*m,r[10]=(1-(f+b))*m,r[11]=0,r[12]=e.x,r[13]=e.y,r[14]=e.z,r[15]=1,this}decompose(e,t,n){const r=this.elements;e.x=r[12],e.y=r[13],e.z=r[14];const s=this.determinantAffine();if(s===0)return n.set(1,1,1),t.identity(),this;let o=Bs.set(r[0],r[1],r[2]).length();const a=Bs.set(r[4],r[5],r[6]).length(),c=Bs.set(r[8],r[9],r[10]).length();s<0&&(o=-o),Ii.copy(this);const l=1/o,h=1/a,d=1/c;return Ii.elements[0]*=l,Ii.elements[1]*=l,Ii.elements[2]*=l,Ii.elements[4]*=h,Ii.elements[5]*=h,Ii.elements[6]*=h,Ii.elements[8]*=d,Ii.elements[9]*=d,Ii.elements[10]*=d,t.setFromRotationMatrix(Ii),n.x=o,n.y=a,n.z=c,this}makePerspective(e,t,n,r,s,o,a=Hi,c=!1){const l=this.elements,h=2*s/(t-e),d=2*s/(n-r),f=(t+e)/(t-e),p=(n+r)/(n-r);let _,b;if(c)_=s/(o-s),b=o*s/(o-s);else if(a===Hi)_=-(o+s)/(o-s),b=-2*o*s/(o-s);else if(a===ga)_=-o/(o-s),b=-o*s/(o-s);else throw new Error("THREE.Matrix4.makePerspective(): Invalid coordinate system: "+a);return l[0]=h,l[4]=0,l[8]=f,l[12]=0,l[1]=0,l[5]=d,l[9]=p,l[13]=0,l[2]=0,l[6]=0,l[10]=_,l[14]=b,l[3]=0,l[7]=0,l[11]=-1,l[15]=0,this}makeOrthographic(e,t,n,r,s,o,a=Hi,c=!1){const l=this.elements,h=2/(t-e),d=2/(n-r),f=-(t+e)/(t-e),p=-(n+r)/(n-r);let _,b;if(c)_=1/(o-s),b=o/(o-s);else if(a===Hi)_=-2/(o-s),b=-(o+s)/(o-s);else if(a===ga)_=-1/(o-s),b=-s/(o-s);else throw new Error("THREE.Matrix4.makeOrthographic(): Invalid coordinate system: "+a);return l[0]=h,l[4]=0,l[8]=0,l[12]=f,l[1]=0,l[5]=d,l[9]=0,l[13]=p,l[2]=0,l[6]=0,l[10]=_,l[14]=b,l[3]=0,l[7]=0,l[11]=0,l[15]=1,this}equals(e){const t=this.elements,n=e.elements;for(let r=0;r<16;r++)if(t[r]!==n[r])return!1;return!0}fromArray(e,t=0){for(let n=0;n<16;n++)this.elements[n]=e[n+t];return this}toArray(e=[],t=0){const n=this.elements;return e[t]=n[0],e[t+1]=n[1],e[t+2]=n[2],e[t+3]=n[3],e[t+4]=n[4],e[t+5]=n[5],e[t+6]=n[6],e[t+7]=n[7],e[t+8]=n[8],e[t+9]=n[9],e[t+10]=n[10],e[t+11]=n[11],e[t+12]=n[12],e[t+13]=n[13],e[t+14]=n[14],e[t+15]=n[15],e}}const Bs=new X,Ii=new yt,XS=new X(0,0,0),qS=new X(1,1,1),Or=new X,Ba=new X,mi=new X,tm=new yt,nm=new Fn;class Ar{constructor(e=0,t=0,n=0,r=Ar.DEFAULT_ORDER){this.isEuler=!0,this._x=e,this._y=t,this._z=n,this._order=r}get x(){return this._x}set x(e){this._x=e,this._onChangeCallback()}get y(){return this._y}set y(e){this._y=e,this._onChangeCallback()}get z(){return this._z}set z(e){this._z=e,this._onChangeCallback()}get order(){return this._order}set order(e){this._order=e,this._onChangeCallback()}set(e,t,n,r=this._order){return this._x=e,this._y=t,this._z=n,this._order=r,this._onChangeCallback(),this}clone(){return new this.constructor(this._x,this._y,this._z,this._order)}copy(e){return this._x=e._x,this._y=e._y,this._z=e._z,this._order=e._order,this._onChangeCallback(),this}setFromRotationMatrix(e,t=this._order,n=!0){const r=e.elements,s=r[0],o=r[4],a=r[8],c=r[1],l=r[5],h=r[9],d=r[2],f=r[6],p=r[10];switch(t){case"XYZ":this._y=Math.asin(ot(a,-1,1)),Math.abs(a)<.9999999?(this._x=Math.atan2(-h,p),this._z=Math.atan2(-o,s)):(this._x=Math.atan2(f,l),this._z=0);break;case"YXZ":this._x=Math.asin(-ot(h,-1,1)),Math.abs(h)<.9999999?(this._y=Math.atan2(a,p),this._z=Math.atan2(c,l)):(this._y=Math.atan2(-d,s),this._z=0);break;case"ZXY":this._x=Math.asin(ot(f,-1,1)),Math.abs(f)<.9999999?(this._y=Math.atan2(-d,p),this._z=Math.atan2(-o,l)):(this._y=0,this._z=Math.atan2(c,s));break;case"ZYX":this._y=Math.asin(-ot(d,-1,1)),Math.abs(d)<.9999999?(this._x=Math.atan2(f,p),this._z=Math.atan2(c,s)):(this._x=0,this._z=Math.atan2(-o,l));break;case"YZX":this._z=Math.asin(ot(c,-1,1)),Math.abs(c)<.9999999?(this._x=Math.atan2(-h,l),this._y=Math.atan2(-d,s)):(this._x=0,this._y=Math.atan2(a,p));break;case"XZY":this._z=Math.asin(-ot(o,-1,1)),Math.abs(o)<.9999999?(this._x=Math.atan2(f,l),this._y=Math.atan2(a,s)):(this._x=Math.atan2(-h,p),this._y=0);break;default:Qe("Euler: .setFromRotationMatrix() encountered an unknown order: "+t)}return this._order=t,n===!0&&this._onChangeCallback(),this}setFromQuaternion(e,t,n){return tm.makeRotationFromQuaternion(e),this.setFromRotationMatrix(tm,t,n)}setFromVector3(e,t=this._order){return this.set(e.x,e.y,e.z,t)}reorder(e){return nm.setFromEuler(this),this.setFromQuaternion(nm,e)}equals(e){return e._x===this._x&&e._y===this._y&&e._z===this._z&&e._order===this._order}fromArray(e){return this._x=e[0],this._y=e[1],this._z=e[2],e[3]!==void 0&&(this._order=e[3]),this._onChangeCallback(),this}toArray(e=[],t=0){return e[t]=this._x,e[t+1]=this._y,e[t+2]=this._z,e[t+3]=this._order,e}_onChange(e){return this._onChangeCallback=e,this}_onChangeCallback(){}*[Symbol.iterator](){yield this._x,yield this._y,yield this._z,yield this._order}}Ar.DEFAULT_ORDER="XYZ";class Xf{constructor(){this.mask=1}set(e){this.mask=(1<<e|0)>>>0}enable(e){this.mask|=1<<e|0}enableAll(){this.mask=-1}toggle(e){this.mask^=1<<e|0}disable(e){this.mask&=~(1<<e|0)}disableAll(){this.mask=0}test(e){return(this.mask&e.mask)!==0}isEnabled(e){return(this.mask&(1<<e|0))!==0}}let YS=0;const im=new X,zs=new Fn,mr=new yt,za=new X,ko=new X,$S=new X,KS=new Fn,rm=new X(1,0,0),sm=new X(0,1,0),om=new X(0,0,1),am={type:"added"},ZS={type:"removed"},Hs={type:"childadded",child:null},Mu={type:"childremoved",child:null};class fn extends es{constructor(){super(),this.isObject3D=!0,Object.defineProperty(this,"id",{value:YS++}),this.uuid=ts(),this.name="",this.type="Object3D",this.parent=null,this.children=[],this.up=fn.DEFAULT_UP.clone();const e=new X,t=new Ar,n=new Fn,r=new X(1,1,1);function s(){n.setFromEuler(t,!1)}function o(){t.setFromQuaternion(n,void 0,!1)}t._onChange(s),n._onChange(o),Object.defineProperties(this,{position:{configurable:!0,enumerable:!0,value:e},rotation:{configurable:!0,enumerable:!0,value:t},quaternion:{configurable:!0,enumerable:!0,value:n},scale:{configurable:!0,enumerable:!0,value:r},modelViewMatrix:{value:new yt},normalMatrix:{value:new at}}),this.matrix=new yt,this.matrixWorld=new yt,this.matrixAutoUpdate=fn.DEFAULT_MATRIX_AUTO_UPDATE,this.matrixWorldAutoUpdate=fn.DEFAULT_MATRIX_WORLD_AUTO_UPDATE,this.matrixWorldNeedsUpdate=!1,this.layers=new Xf,this.visible=!0,this.castShadow=!1,this.receiveShadow=!1,this.frustumCulled=!0,this.renderOrder=0,this.animations=[],this.customDepthMaterial=void 0,this.customDistanceMaterial=void 0,this.static=!1,this.userData={},this.pivot=null}onBeforeShadow(){}onAfterShadow(){}onBeforeRender(){}onAfterRender(){}applyMatrix4(e){this.matrixAutoUpdate&&this.updateMatrix(),this.matrix.premultiply(e),this.matrix.decompose(this.position,this.quaternion,this.scale),this.pivot!==null&&this.position.copy(this.pivot).applyMatrix4(this.matrix).sub(this.pivot)}applyQuaternion(e){return this.quaternion.premultiply(e),this}setRotationFromAxisAngle(e,t){this.quaternion.setFromAxisAngle(e,t)}setRotationFromEuler(e){this.quaternion.setFromEuler(e,!0)}setRotationFromMatrix(e){this.quaternion.setFromRotationMatrix(e)}setRotationFromQuaternion(e){this.quaternion.copy(e)}rotateOnAxis(e,t){return zs.setFromAxisAngle(e,t),this.quaternion.multiply(zs),this}rotateOnWorldAxis(e,t){return zs.setFromAxisAngle(e,t),this.quaternion.premultiply(zs),this}rotateX(e){return this.rotateOnAxis(rm,e)}rotateY(e){return this.rotateOnAxis(sm,e)}rotateZ(e){return this.rotateOnAxis(om,e)}translateOnAxis(e,t){return im.copy(e).applyQuaternion(this.quaternion),this.position.add(im.multiplyScalar(t)),this}translateX(e){return this.translateOnAxis(rm,e)}translateY(e){return this.translateOnAxis(sm,e)}translateZ(e){return this.translateOnAxis(om,e)}localToWorld(e){return this.updateWorldMatrix(!0,!1),e.applyMatrix4(this.matrixWorld)}worldToLocal(e){return this.updateWorldMatrix(!0,!1),e.applyMatrix4(mr.copy(this.matrixWorld).invert())}lookAt(e,t,n){e.isVector3?za.copy(e):za.set(e,t,n);const r=this.parent;this.updateWorldMatrix(!0,!1),ko.setFromMatrixPosition(this.matrixWorld),this.isCamera||this.isLight?mr.lookAt(ko,za,this.up):mr.lookAt(za,ko,this.up),this.quaternion.setFromRotationMatrix(mr),r&&(mr.extractRotation(r.matrixWorld),zs.setFromRotationMatrix(mr),this.quaternion.premultiply(zs.invert()))}add(e){if(arguments.length>1){for(let t=0;t<arguments.length;t++)this.add(arguments[t]);return this}return e===this?(wt("Object3D.add: object can't be added as a child of itself.",e),this):(e&&e.isObject3D?(e.removeFromParent(),e.parent=this,this.children.push(e),e.dispatchEvent(am),Hs.child=e,this.dispatchEvent(Hs),Hs.child=null):wt("Object3D.add: object not an instance of THREE.Object3D.",e),this)}remove(e){if(arguments.length>1){for(let n=0;n<arguments.length;n++)this.remove(arguments[n]);return this}const t=this.children.indexOf(e);return t!==-1&&(e.parent=null,this.children.splice(t,1),e.dispatchEvent(ZS),Mu.child=e,this.dispatchEvent(Mu),Mu.child=null),this}removeFromParent(){const e=this.parent;return e!==null&&e.remove(this),this}clear(){return this.remove(...this.children)}attach(e){return this.updateWorldMatrix(!0,!1),mr.copy(this.matrixWorld).invert(),e.parent!==null&&(e.parent.updateWorldMatrix(!0,!1),mr.multiply(e.parent.matrixWorld)),e.applyMatrix4(mr),e.removeFromParent(),e.parent=this,this.children.push(e),e.updateWorldMatrix(!1,!0),e.dispatchEvent(am),Hs.child=e,this.dispatchEvent(Hs),Hs.child=null,this}getObjectById(e){return this.getObjectByProperty("id",e)}getObjectByName(e){return this.getObjectByProperty("name",e)}getObjectByProperty(e,t){if(this[e]===t)return this;for(let n=0,r=this.children.length;n<r;n++){const o=this.children[n].getObjectByProperty(e,t);if(o!==void 0)return o}}getObjectsByProperty(e,t,n=[]){this[e]===t&&n.push(this);const r=this.children;for(let s=0,o=r.length;s<o;s++)r[s].getObjectsByProperty(e,t,n);return n}getWorldPosition(e){return this.updateWorldMatrix(!0,!1),e.setFromMatrixPosition(this.matrixWorld)}getWorldQuaternion(e){return this.updateWorldMatrix(!0,!1),this.matrixWorld.decompose(ko,e,$S),e}getWorldScale(e){return this.updateWorldMatrix(!0,!1),this.matrixWorld.decompose(ko,KS,e),e}getWorldDirection(e){this.updateWorldMatrix(!0,!1);const t=this.matrixWorld.elements;return e.set(t[8],t[9],t[10]).normalize()}raycast(){}intersectsFrustum(){return!0}traverse(e){e(this);const t=this.children;for(let n=0,r=t.length;n<r;n++)t[n].traverse(e)}traverseVisible(e){if(this.visible===!1)return;e(this);const t=this.children;for(let n=0,r=t.length;n<r;n++)t[n].traverseVisible(e)}traverseAncestors(e){const t=this.parent;t!==null&&(e(t),t.traverseAncestors(e))}updateMatrix(){this.matrix.compose(this.position,this.quaternion,this.scale);const e=this.pivot;if(e!==null){const t=e.x,n=e.y,r=e.z,s=this.matrix.elements;s[12]+=t-s[0]*t-s[4]*n-s[8]*r,s[13]+=n-s[1]*t-s[5]*n-s[9]*r,s[14]+=r-s[2]*t-s[6]*n-s[10]*r}this.matrixWorldNeedsUpdate=!0}updateMatrixWorld(e){this.matrixAutoUpdate&&this.updateMatrix(),(this.matrixWorldNeedsUpdate||e)&&(this.matrixWorldAutoUpdate===!0&&(this.parent===null?this.matrixWorld.copy(this.matrix):this.matrixWorld.multiplyMatrices(this.parent.matrixWorld,this.matrix)),this.matrixWorldNeedsUpdate=!1,e=!0);const t=this.children;for(let n=0,r=t.length;n<r;n++)t[n].updateMatrixWorld(e)}updateWorldMatrix(e,t,n=!1){const r=this.parent;if(e===!0&&r!==null&&r.updateWorldMatrix(!0,!1),this.matrixAutoUpdate&&this.updateMatrix(),(this.matrixWorldNeedsUpdate||n)&&(this.matrixWorldAutoUpdate===!0&&(this.parent===null?this.matrixWorld.copy(this.matrix):this.matrixWorld.multiplyMatrices(this.parent.matrixWorld,this.matrix)),this.matrixWorldNeedsUpdate=!1,n=!0),t===!0){const s=this.children;for(let o=0,a=s.length;o<a;o++)s[o].updateWorldMatrix(!1,!0,n)}}toJSON(e){const t=e===void 0||typeof e=="string",n={};t&&(e={geometries:{},materials:{},textures:{},images:{},shapes:{},skeletons:{},animations:{},nodes:{}},n.metadata={version:4.7,type:"Object",generator:"Object3D.toJSON"});const r={};r.uuid=this.uuid,r.type=this.type,r.name=this.name,r.castShadow=this.castShadow,r.receiveShadow=this.receiveShadow,r.visible=this.visible,r.frustumCulled=this.frustumCulled,r.renderOrder=this.renderOrder,r.static=this.static,r.matrixAutoUpdate=this.matrixAutoUpdate,Object.keys(this.userData).length>0&&(r.userData=this.userData),r.layers=this.layers.mask,r.matrix=this.matrix.toArray(),r.up=this.up.toArray(),this.pivot!==null&&(r.pivot=this.pivot.toArray()),this.morphTargetDictionary!==void 0&&(r.morphTargetDictionary=Object.assign({},this.morphTargetDictionary)),this.morphTargetInfluences!==void 0&&(r.morphTargetInfluences=this.morphTargetInfluences.slice()),this.isInstancedMesh&&(r.type="InstancedMesh",r.count=this.count,r.instanceMatrix=this.instanceMatrix.toJSON(),this.instanceColor!==null&&(r.instanceColor=this.instanceColor.toJSON())),this.isBatchedMesh&&(r.type="BatchedMesh",r.perObjectFrustumCulled=this.perObjectFrustumCulled,r.sortObjects=this.sortObjects,r.drawRanges=this._drawRanges,r.reservedRanges=this._reservedRanges,r.geometryInfo=this._geometryInfo.map(a=>({...a,boundingBox:a.boundingBox?a.boundingBox.toJSON():void 0,boundingSphere:a.boundingSphere?a.boundingSphere.toJSON():void 0})),r.instanceInfo=this._instanceInfo.map(a=>({...a})),r.availableInstanceIds=this._availableInstanceIds.slice(),r.availableGeometryIds=this._availableGeometryIds.slice(),r.nextIndexStart=this._nextIndexStart,r.nextVertexStart=this._nextVertexStart,r.geometryCount=this._geometryCount,r.maxInstanceCount=this._maxInstanceCount,r.maxVertexCount=this._maxVertexCount,r.maxIndexCount=this._maxIndexCount,r.geometryInitialized=this._geometryInitialized,r.matricesTexture=this._matricesTexture.toJSON(e),r.indirectTexture=this._indirectTexture.toJSON(e),this._colorsTexture!==null&&(r.colorsTexture=this._colorsTexture.toJSON(e)),this.boundingSphere!==null&&(r.boundingSphere=this.boundingSphere.toJSON()),this.boundingBox!==null&&(r.boundingBox=this.boundingBox.toJSON()));function s(a,c){return a[c.uuid]===void 0&&(a[c.uuid]=c.toJSON(e)),c.uuid}if(this.isScene)this.background&&(this.background.isColor?r.background=this.background.toJSON():this.background.isTexture&&(r.background=this.background.toJSON(e).uuid)),this.environment&&this.environment.isTexture&&this.environment.isRenderTargetTexture!==!0&&(r.environment=this.environment.toJSON(e).uuid);else if(this.isMesh||this.isLine||this.isPoints){r.geometry=s(e.geometries,this.geometry);const a=this.geometry.parameters;if(a!==void 0&&a.shapes!==void 0){const c=a.shapes;if(Array.isArray(c))for(let l=0,h=c.length;l<h;l++){const d=c[l];s(e.shapes,d)}else s(e.shapes,c)}}if(this.isSkinnedMesh&&(r.bindMode=this.bindMode,r.bindMatrix=this.bindMatrix.toArray(),this.skeleton!==void 0&&(s(e.skeletons,this.skeleton),r.skeleton=this.skeleton.uuid)),this.material!==void 0)if(Array.isArray(this.material)){const a=[];for(let c=0,l=this.material.length;c<l;c++)a.push(s(e.materials,this.material[c]));r.material=a}else r.material=s(e.materials,this.material);if(this.children.length>0){r.children=[];for(let a=0;a<this.children.length;a++)r.children.push(this.children[a].toJSON(e).object)}if(this.animations.length>0){r.animations=[];for(let a=0;a<this.animations.length;a++){const c=this.animations[a];r.animations.push(s(e.animations,c))}}if(t){const a=o(e.geometries),c=o(e.materials),l=o(e.textures),h=o(e.images),d=o(e.shapes),f=o(e.skeletons),p=o(e.animations),_=o(e.nodes);a.length>0&&(n.geometries=a),c.length>0&&(n.materials=c),l.length>0&&(n.textures=l),h.length>0&&(n.images=h),d.length>0&&(n.shapes=d),f.length>0&&(n.skeletons=f),p.length>0&&(n.animations=p),_.length>0&&(n.nodes=_)}return n.object=r,n;function o(a){const c=[];for(const l in a){const h=a[l];delete h.metadata,c.push(h)}return c}}clone(e){return new this.constructor().copy(this,e)}copy(e,t=!0){if(this.name=e.name,this.up.copy(e.up),this.position.copy(e.position),this.rotation.order=e.rotation.order,this.quaternion.copy(e.quaternion),this.scale.copy(e.scale),this.pivot=e.pivot!==null?e.pivot.clone():null,this.matrix.copy(e.matrix),this.matrixWorld.copy(e.matrixWorld),this.matrixAutoUpdate=e.matrixAutoUpdate,this.matrixWorldAutoUpdate=e.matrixWorldAutoUpdate,this.matrixWorldNeedsUpdate=e.matrixWorldNeedsUpdate,this.layers.mask=e.layers.mask,this.visible=e.visible,this.castShadow=e.castShadow,this.receiveShadow=e.receiveShadow,this.frustumCulled=e.frustumCulled,this.renderOrder=e.renderOrder,this.static=e.static,this.animations=e.animations.slice(),this.userData=JSON.parse(JSON.stringify(e.userData)),t===!0)for(let n=0;n<e.children.length;n++){const r=e.children[n];this.add(r.clone())}return this}dispose(){this.dispatchEvent({type:"dispose"})}}fn.DEFAULT_UP=new X(0,1,0);fn.DEFAULT_MATRIX_AUTO_UPDATE=!0;fn.DEFAULT_MATRIX_WORLD_AUTO_UPDATE=!0;class ro extends fn{constructor(){super(),this.isGroup=!0,this.type="Group"}}const jS={type:"move"};class bu{constructor(){this._targetRay=null,this._grip=null,this._hand=null}getHandSpace(){return this._hand===null&&(this._hand=new ro,this._hand.matrixAutoUpdate=!1,this._hand.visible=!1,this._hand.joints={},this._hand.inputState={pinching:!1}),this._hand}getTargetRaySpace(){return this._targetRay===null&&(this._targetRay=new ro,this._targetRay.matrixAutoUpdate=!1,this._targetRay.visible=!1,this._targetRay.hasLinearVelocity=!1,this._targetRay.linearVelocity=new X,this._targetRay.hasAngularVelocity=!1,this._targetRay.angularVelocity=new X),this._targetRay}getGripSpace(){return this._grip===null&&(this._grip=new ro,this._grip.matrixAutoUpdate=!1,this._grip.visible=!1,this._grip.hasLinearVelocity=!1,this._grip.linearVelocity=new X,this._grip.hasAngularVelocity=!1,this._grip.angularVelocity=new X,this._grip.eventsEnabled=!1),this._grip}dispatchEvent(e){return this._targetRay!==null&&this._targetRay.dispatchEvent(e),this._grip!==null&&this._grip.dispatchEvent(e),this._hand!==null&&this._hand.dispatchEvent(e),this}connect(e){if(e&&e.hand){const t=this._hand;if(t)for(const n of e.hand.values())this._getHandJoint(t,n)}return this.dispatchEvent({type:"connected",data:e}),this}disconnect(e){return this.dispatchEvent({type:"disconnected",data:e}),this._targetRay!==null&&(this._targetRay.visible=!1),this._grip!==null&&(this._grip.visible=!1),this._hand!==null&&(this._hand.visible=!1),this}update(e,t,n){let r=null,s=null,o=null;const a=this._targetRay,c=this._grip,l=this._hand;if(e&&t.session.visibilityState!=="visible-blurred"){if(l&&e.hand){o=!0;for(const b of e.hand.values()){const g=t.getJointPose(b,n),v=this._getHandJoint(l,b);g!==null&&(v.matrix.fromArray(g.transform.matrix),v.matrix.decompose(v.position,v.quaternion,v.scale),v.matrixWorldNeedsUpdate=!0,v.jointRadius=g.radius),v.visible=g!==null}const h=l.joints["index-finger-tip"],d=l.joints["thumb-tip"],f=h.position.distanceTo(d.position),p=.02,_=.005;l.inputState.pinching&&f>p+_?(l.inputState.pinching=!1,this.dispatchEvent({type:"pinchend",handedness:e.handedness,target:this})):!l.inputState.pinching&&f<=p-_&&(l.inputState.pinching=!0,this.dispatchEvent({type:"pinchstart",handedness:e.handedness,target:this}))}else c!==null&&e.gripSpace&&(s=t.getPose(e.gripSpace,n),s!==null&&(c.matrix.fromArray(s.transform.matrix),c.matrix.decompose(c.position,c.quaternion,c.scale),c.matrixWorldNeedsUpdate=!0,s.linearVelocity?(c.hasLinearVelocity=!0,c.linearVelocity.copy(s.linearVelocity)):c.hasLinearVelocity=!1,s.angularVelocity?(c.hasAngularVelocity=!0,c.angularVelocity.copy(s.angularVelocity)):c.hasAngularVelocity=!1,c.eventsEnabled&&c.dispatchEvent({type:"gripUpdated",data:e,target:this})));a!==null&&(r=t.getPose(e.targetRaySpace,n),r===null&&s!==null&&(r=s),r!==null&&(a.matrix.fromArray(r.transform.matrix),a.matrix.decompose(a.position,a.quaternion,a.scale),a.matrixWorldNeedsUpdate=!0,r.linearVelocity?(a.hasLinearVelocity=!0,a.linearVelocity.copy(r.linearVelocity)):a.hasLinearVelocity=!1,r.angularVelocity?(a.hasAngularVelocity=!0,a.angularVelocity.copy(r.angularVelocity)):a.hasAngularVelocity=!1,this.dispatchEvent(jS)))}return a!==null&&(a.visible=r!==null),c!==null&&(c.visible=s!==null),l!==null&&(l.visible=o!==null),this}_getHandJoint(e,t){if(e.joints[t.jointName]===void 0){const n=new ro;n.matrixAutoUpdate=!1,n.visible=!1,e.joints[t.jointName]=n,e.add(n)}return e.joints[t.jointName]}}const u0={aliceblue:15792383,antiquewhite:16444375,aqua:65535,aquamarine:8388564,azure:15794175,beige:16119260,bisque:16770244,black:0,blanchedalmond:16772045,blue:255,blueviolet:9055202,brown:10824234,burlywood:14596231,cadetblue:6266528,chartreuse:8388352,chocolate:13789470,coral:16744272,cornflowerblue:6591981,cornsilk:16775388,crimson:14423100,cyan:65535,darkblue:139,darkcyan:35723,darkgoldenrod:12092939,darkgray:11119017,darkgreen:25600,darkgrey:11119017,darkkhaki:12433259,darkmagenta:9109643,darkolivegreen:5597999,darkorange:16747520,darkorchid:10040012,darkred:9109504,darksalmon:15308410,darkseagreen:9419919,darkslateblue:4734347,darkslategray:3100495,darkslategrey:3100495,darkturquoise:52945,darkviolet:9699539,deeppink:16716947,deepskyblue:49151,dimgray:6908265,dimgrey:6908265,dodgerblue:2003199,firebrick:11674146,floralwhite:16775920,forestgreen:2263842,fuchsia:16711935,gainsboro:14474460,ghostwhite:16316671,gold:16766720,goldenrod:14329120,gray:8421504,green:32768,greenyellow:11403055,grey:8421504,honeydew:15794160,hotpink:16738740,indianred:13458524,indigo:4915330,ivory:16777200,khaki:15787660,lavender:15132410,lavenderblush:16773365,lawngreen:8190976,lemonchiffon:16775885,lightblue:11393254,lightcoral:15761536,lightcyan:14745599,lightgoldenrodyellow:16448210,lightgray:13882323,lightgreen:9498256,lightgrey:13882323,lightpink:16758465,lightsalmon:16752762,lightseagreen:2142890,lightskyblue:8900346,lightslategray:7833753,lightslategrey:7833753,lightsteelblue:11584734,lightyellow:16777184,lime:65280,limegreen:3329330,linen:16445670,magenta:16711935,maroon:8388608,mediumaquamarine:6737322,mediumblue:205,mediumorchid:12211667,mediumpurple:9662683,mediumseagreen:3978097,mediumslateblue:8087790,mediumspringgreen:64154,mediumturquoise:4772300,mediumvioletred:13047173,midnightblue:1644912,mintcream:16121850,mistyrose:16770273,moccasin:16770229,navajowhite:16768685,navy:128,oldlace:16643558,olive:8421376,olivedrab:7048739,orange:16753920,orangered:16729344,orchid:14315734,palegoldenrod:15657130,palegreen:10025880,paleturquoise:11529966,palevioletred:14381203,papayawhip:16773077,peachpuff:16767673,peru:13468991,pink:16761035,plum:14524637,powderblue:11591910,purple:8388736,rebeccapurple:6697881,red:16711680,rosybrown:12357519,royalblue:4286945,saddlebrown:9127187,salmon:16416882,sandybrown:16032864,seagreen:3050327,seashell:16774638,sienna:10506797,silver:12632256,skyblue:8900331,slateblue:6970061,slategray:7372944,slategrey:7372944,snow:16775930,springgreen:65407,steelblue:4620980,tan:13808780,teal:32896,thistle:14204888,tomato:16737095,turquoise:4251856,violet:15631086,wheat:16113331,white:16777215,whitesmoke:16119285,yellow:16776960,yellowgreen:10145074},kr={h:0,s:0,l:0},Ha={h:0,s:0,l:0};function Eu(i,e,t){return t<0&&(t+=1),t>1&&(t-=1),t<1/6?i+(e-i)*6*t:t<1/2?e:t<2/3?i+(e-i)*6*(2/3-t):i}class ht{constructor(e,t,n){return this.isColor=!0,this.r=1,this.g=1,this.b=1,this.set(e,t,n)}set(e,t,n){if(t===void 0&&n===void 0){const r=e;r&&r.isColor?this.copy(r):typeof r=="number"?this.setHex(r):typeof r=="string"&&this.setStyle(r)}else this.setRGB(e,t,n);return this}setScalar(e){return this.r=e,this.g=e,this.b=e,this}setHex(e,t=Ti){return e=Math.floor(e),this.r=(e>>16&255)/255,this.g=(e>>8&255)/255,this.b=(e&255)/255,xt.colorSpaceToWorking(this,t),this}setRGB(e,t,n,r=xt.workingColorSpace){return this.r=e,this.g=t,this.b=n,xt.colorSpaceToWorking(this,r),this}setHSL(e,t,n,r=xt.workingColorSpace){if(e=Hf(e,1),t=ot(t,0,1),n=ot(n,0,1),t===0)this.r=this.g=this.b=n;else{const s=n<=.5?n*(1+t):n+t-n*t,o=2*n-s;this.r=Eu(o,s,e+1/3),this.g=Eu(o,s,e),this.b=Eu(o,s,e-1/3)}return xt.colorSpaceToWorking(this,r),this}setStyle(e,t=Ti){function n(s){s!==void 0&&parseFloat(s)<1&&Qe("Color: Alpha component of "+e+" will be ignored.")}let r;if(r=/^(\w+)\(([^\)]*)\)/.exec(e)){let s;const o=r[1],a=r[2];switch(o){case"rgb":case"rgba":if(s=/^\s*(\d+)\s*,\s*(\d+)\s*,\s*(\d+)\s*(?:,\s*(\d+(?:\.\d+)?|\.\d+)\s*)?$/.exec(a))return n(s[4]),this.setRGB(Math.min(255,parseInt(s[1],10))/255,Math.min(255,parseInt(s[2],10))/255,Math.min(255,parseInt(s[3],10))/255,t);if(s=/^\s*(\d+(?:\.\d+)?|\.\d+)\%\s*,\s*(\d+(?:\.\d+)?|\.\d+)\%\s*,\s*(\d+(?:\.\d+)?|\.\d+)\%\s*(?:,\s*(\d+(?:\.\d+)?|\.\d+)\s*)?$/.exec(a))return n(s[4]),this.setRGB(Math.min(100,parseFloat(s[1]))/100,Math.min(100,parseFloat(s[2]))/100,Math.min(100,parseFloat(s[3]))/100,t);break;case"hsl":case"hsla":if(s=/^\s*([+-]?(?:\d+(?:\.\d+)?|\.\d+))\s*,\s*(\d+(?:\.\d+)?|\.\d+)\%\s*,\s*(\d+(?:\.\d+)?|\.\d+)\%\s*(?:,\s*(\d+(?:\.\d+)?|\.\d+)\s*)?$/.exec(a))return n(s[4]),this.setHSL(parseFloat(s[1])/360,parseFloat(s[2])/100,parseFloat(s[3])/100,t);break;default:Qe("Color: Unknown color model "+e)}}else if(r=/^\#([A-Fa-f\d]+)$/.exec(e)){const s=r[1],o=s.length;if(o===3)return this.setRGB(parseInt(s.charAt(0),16)/15,parseInt(s.charAt(1),16)/15,parseInt(s.charAt(2),16)/15,t);if(o===6)return this.setHex(parseInt(s,16),t);Qe("Color: Invalid hex color "+e)}else if(e&&e.length>0)return this.setColorName(e,t);return this}setColorName(e,t=Ti){const n=u0[e.toLowerCase()];return n!==void 0?this.setHex(n,t):Qe("Color: Unknown color "+e),this}clone(){return new this.constructor(this.r,this.g,this.b)}copy(e){return this.r=e.r,this.g=e.g,this.b=e.b,this}copySRGBToLinear(e){return this.r=Tr(e.r),this.g=Tr(e.g),this.b=Tr(e.b),this}copyLinearToSRGB(e){return this.r=fo(e.r),this.g=fo(e.g),this.b=fo(e.b),this}convertSRGBToLinear(){return this.copySRGBToLinear(this),this}convertLinearToSRGB(){return this.copyLinearToSRGB(this),this}getHex(e=Ti){return xt.workingToColorSpace(Xn.copy(this),e),Math.round(ot(Xn.r*255,0,255))*65536+Math.round(ot(Xn.g*255,0,255))*256+Math.round(ot(Xn.b*255,0,255))}getHexString(e=Ti){return("000000"+this.getHex(e).toString(16)).slice(-6)}getHSL(e,t=xt.workingColorSpace){xt.workingToColorSpace(Xn.copy(this),t);const n=Xn.r,r=Xn.g,s=Xn.b,o=Math.max(n,r,s),a=Math.min(n,r,s);let c,l;const h=(a+o)/2;if(a===o)c=0,l=0;else{const d=o-a;switch(l=h<=.5?d/(o+a):d/(2-o-a),o){case n:c=(r-s)/d+(r<s?6:0);break;case r:c=(s-n)/d+2;break;case s:c=(n-r)/d+4;break}c/=6}return e.h=c,e.s=l,e.l=h,e}getRGB(e,t=xt.workingColorSpace){return xt.workingToColorSpace(Xn.copy(this),t),e.r=Xn.r,e.g=Xn.g,e.b=Xn.b,e}getStyle(e=Ti){xt.workingToColorSpace(Xn.copy(this),e);const t=Xn.r,n=Xn.g,r=Xn.b;return e!==Ti?`color(${e} ${t.toFixed(3)} ${n.toFixed(3)} ${r.toFixed(3)})`:`rgb(${Math.round(t*255)},${Math.round(n*255)},${Math.round(r*255)})`}offsetHSL(e,t,n){return this.getHSL(kr),this.setHSL(kr.h+e,kr.s+t,kr.l+n)}add(e){return this.r+=e.r,this.g+=e.g,this.b+=e.b,this}addColors(e,t){return this.r=e.r+t.r,this.g=e.g+t.g,this.b=e.b+t.b,this}addScalar(e){return this.r+=e,this.g+=e,this.b+=e,this}sub(e){return this.r=Math.max(0,this.r-e.r),this.g=Math.max(0,this.g-e.g),this.b=Math.max(0,this.b-e.b),this}multiply(e){return this.r*=e.r,this.g*=e.g,this.b*=e.b,this}multiplyScalar(e){return this.r*=e,this.g*=e,this.b*=e,this}lerp(e,t){return this.r+=(e.r-this.r)*t,this.g+=(e.g-this.g)*t,this.b+=(e.b-this.b)*t,this}lerpColors(e,t,n){return this.r=e.r+(t.r-e.r)*n,this.g=e.g+(t.g-e.g)*n,this.b=e.b+(t.b-e.b)*n,this}lerpHSL(e,t){this.getHSL(kr),e.getHSL(Ha);const n=ca(kr.h,Ha.h,t),r=ca(kr.s,Ha.s,t),s=ca(kr.l,Ha.l,t);return this.setHSL(n,r,s),this}setFromVector3(e){return this.r=e.x,this.g=e.y,this.b=e.z,this}applyMatrix3(e){const t=this.r,n=this.g,r=this.b,s=e.elements;return this.r=s[0]*t+s[3]*n+s[6]*r,this.g=s[1]*t+s[4]*n+s[7]*r,this.b=s[2]*t+s[5]*n+s[8]*r,this}equals(e){return e.r===this.r&&e.g===this.g&&e.b===this.b}fromArray(e,t=0){return this.r=e[t],this.g=e[t+1],this.b=e[t+2],this}toArray(e=[],t=0){return e[t]=this.r,e[t+1]=this.g,e[t+2]=this.b,e}fromBufferAttribute(e,t){return this.r=e.getX(t),this.g=e.getY(t),this.b=e.getZ(t),this}toJSON(){return this.getHex()}*[Symbol.iterator](){yield this.r,yield this.g,yield this.b}}const Xn=new ht;ht.NAMES=u0;let JS=class extends fn{constructor(){super(),this.isScene=!0,this.type="Scene",this.background=null,this.environment=null,this.fog=null,this.backgroundBlurriness=0,this.backgroundIntensity=1,this.backgroundRotation=new Ar,this.environmentIntensity=1,this.environmentRotation=new Ar,this.overrideMaterial=null,typeof __THREE_DEVTOOLS__<"u"&&__THREE_DEVTOOLS__.dispatchEvent(new CustomEvent("observe",{detail:this}))}copy(e,t){return super.copy(e,t),this.background=e.background!==null?e.background.clone():null,this.environment=e.environment!==null?e.environment.clone():null,this.fog=e.fog!==null?e.fog.clone():null,this.backgroundBlurriness=e.backgroundBlurriness,this.backgroundIntensity=e.backgroundIntensity,this.backgroundRotation.copy(e.backgroundRotation),this.environmentIntensity=e.environmentIntensity,this.environmentRotation.copy(e.environmentRotation),this.overrideMaterial=e.overrideMaterial!==null?e.overrideMaterial.clone():null,this.matrixAutoUpdate=e.matrixAutoUpdate,this}toJSON(e){const t=super.toJSON(e);return this.fog!==null&&(t.object.fog=this.fog.toJSON()),t.object.backgroundBlurriness=this.backgroundBlurriness,t.object.backgroundIntensity=this.backgroundIntensity,t.object.backgroundRotation=this.backgroundRotation.toArray(),t.object.environmentIntensity=this.environmentIntensity,t.object.environmentRotation=this.environmentRotation.toArray(),t}};const Ni=new X,gr=new X,wu=new X,_r=new X,Gs=new X,Vs=new X,lm=new X,Tu=new X,Au=new X,Ru=new X,Cu=new Wt,Pu=new Wt,Lu=new Wt;class Ai{constructor(e=new X,t=new X,n=new X){this.a=e,this.b=t,this.c=n}static getNormal(e,t,n,r){r.subVectors(n,t),Ni.subVectors(e,t),r.cross(Ni);const s=r.lengthSq();return s>0?r.multiplyScalar(1/Math.sqrt(s)):r.set(0,0,0)}static getBarycoord(e,t,n,r,s){Ni.subVectors(r,t),gr.subVectors(n,t),wu.subVectors(e,t);const o=Ni.dot(Ni),a=Ni.dot(gr),c=Ni.dot(wu),l=gr.dot(gr),h=gr.dot(wu),d=o*l-a*a;if(d===0)return s.set(0,0,0),null;const f=1/d,p=(l*c-a*h)*f,_=(o*h-a*c)*f;return s.set(1-p-_,_,p)}static containsPoint(e,t,n,r){return this.getBarycoord(e,t,n,r,_r)===null?!1:_r.x>=0&&_r.y>=0&&_r.x+_r.y<=1}static getInterpolation(e,t,n,r,s,o,a,c){return this.getBarycoord(e,t,n,r,_r)===null?(c.x=0,c.y=0,"z"in c&&(c.z=0),"w"in c&&(c.w=0),null):(c.setScalar(0),c.addScaledVector(s,_r.x),c.addScaledVector(o,_r.y),c.addScaledVector(a,_r.z),c)}static getInterpolatedAttribute(e,t,n,r,s,o){return Cu.setScalar(0),Pu.setScalar(0),Lu.setScalar(0),Cu.fromBufferAttribute(e,t),Pu.fromBufferAttribute(e,n),Lu.fromBufferAttribute(e,r),o.setScalar(0),o.addScaledVector(Cu,s.x),o.addScaledVector(Pu,s.y),o.addScaledVector(Lu,s.z),o}static isFrontFacing(e,t,n,r){return Ni.subVectors(n,t),gr.subVectors(e,t),Ni.cross(gr).dot(r)<0}set(e,t,n){return this.a.copy(e),this.b.copy(t),this.c.copy(n),this}setFromPointsAndIndices(e,t,n,r){return this.a.copy(e[t]),this.b.copy(e[n]),this.c.copy(e[r]),this}setFromAttributeAndIndices(e,t,n,r){return this.a.fromBufferAttribute(e,t),this.b.fromBufferAttribute(e,n),this.c.fromBufferAttribute(e,r),this}clone(){return new this.constructor().copy(this)}copy(e){return this.a.copy(e.a),this.b.copy(e.b),this.c.copy(e.c),this}getArea(){return Ni.subVectors(this.c,this.b),gr.subVectors(this.a,this.b),Ni.cross(gr).length()*.5}getMidpoint(e){return e.addVectors(this.a,this.b).add(this.c).multiplyScalar(1/3)}getNormal(e){return Ai.getNormal(this.a,this.b,this.c,e)}getPlane(e){return e.setFromCoplanarPoints(this.a,this.b,this.c)}getBarycoord(e,t){return Ai.getBarycoord(e,this.a,this.b,this.c,t)}getInterpolation(e,t,n,r,s){return Ai.getInterpolation(e,this.a,this.b,this.c,t,n,r,s)}containsPoint(e){return Ai.containsPoint(e,this.a,this.b,this.c)}isFrontFacing(e){return Ai.isFrontFacing(this.a,this.b,this.c,e)}intersectsBox(e){return e.intersectsTriangle(this)}closestPointToPoint(e,t){const n=this.a,r=this.b,s=this.c;let o,a;Gs.subVectors(r,n),Vs.subVectors(s,n),Tu.subVectors(e,n);const c=Gs.dot(Tu),l=Vs.dot(Tu);if(c<=0&&l<=0)return t.copy(n);Au.subVectors(e,r);const h=Gs.dot(Au),d=Vs.dot(Au);if(h>=0&&d<=h)return t.copy(r);const f=c*d-h*l;if(f<=0&&c>=0&&h<=0&&c-h>0)return o=c/(c-h),t.copy(n).addScaledVector(Gs,o);Ru.subVectors(e,s);const p=Gs.dot(Ru),_=Vs.dot(Ru);if(_>=0&&p<=_)return t.copy(s);const b=p*l-c*_;if(b<=0&&l>=0&&_<=0)return a=l/(l-_),t.copy(n).addScaledVector(Vs,a);const g=h*_-p*d;if(g<=0&&d-h>=0&&p-_>=0)return lm.subVectors(s,r),a=(d-h)/(d-h+(p-_)),t.copy(r).addScaledVector(lm,a);const v=1/(g+b+f);return o=b*v,a=f*v,t.copy(n).addScaledVector(Gs,o).addScaledVector(Vs,a)}equals(e){return e.a.equals(this.a)&&e.b.equals(this.b)&&e.c.equals(this.c)}}class cr{constructor(e=new X(1/0,1/0,1/0),t=new X(-1/0,-1/0,-1/0)){this.isBox3=!0,this.min=e,this.max=t}set(e,t){return this.min.copy(e),this.max.copy(t),this}setFromArray(e){this.makeEmpty();for(let t=0,n=e.length;t<n;t+=3)this.expandByPoint(Ui.fromArray(e,t));return this}setFromBufferAttribute(e){this.makeEmpty();for(let t=0,n=e.count;t<n;t++)this.expandByPoint(Ui.fromBufferAttribute(e,t));return this}setFromPoints(e){this.makeEmpty();for(let t=0,n=e.length;t<n;t++)this.expandByPoint(e[t]);return this}setFromCenterAndSize(e,t){const n=Ui.copy(t).multiplyScalar(.5);return this.min.copy(e).sub(n),this.max.copy(e).add(n),this}setFromObject(e,t=!1){return this.makeEmpty(),this.expandByObject(e,t)}clone(){return new this.constructor().copy(this)}copy(e){return this.min.copy(e.min),this.max.copy(e.max),this}makeEmpty(){return this.min.x=this.min.y=this.min.z=1/0,this.max.x=this.max.y=this.max.z=-1/0,this}isEmpty(){return this.max.x<this.min.x||this.max.y<this.min.y||this.max.z<this.min.z}getCenter(e){return this.isEmpty()?e.set(0,0,0):e.addVectors(this.min,this.max).multiplyScalar(.5)}getSize(e){return this.isEmpty()?e.set(0,0,0):e.subVectors(this.max,this.min)}expandByPoint(e){return this.min.min(e),this.max.max(e),this}expandByVector(e){return this.min.sub(e),this.max.add(e),this}expandByScalar(e){return this.min.addScalar(-e),this.max.addScalar(e),this}expandByObject(e,t=!1){e.updateWorldMatrix(!1,!1);const n=e.geometry;if(n!==void 0){const s=n.getAttribute("position");if(t===!0&&s!==void 0&&e.isInstancedMesh!==!0&&e.isBatchedMesh!==!0)for(let o=0,a=s.count;o<a;o++)e.isMesh===!0?e.getVertexPosition(o,Ui):Ui.fromBufferAttribute(s,o),Ui.applyMatrix4(e.matrixWorld),this.expandByPoint(Ui);else e.boundingBox!==void 0?(e.boundingBox===null&&e.computeBoundingBox(),Ga.copy(e.boundingBox)):(n.boundingBox===null&&n.computeBoundingBox(),Ga.copy(n.boundingBox)),Ga.applyMatrix4(e.matrixWorld),this.union(Ga)}const r=e.children;for(let s=0,o=r.length;s<o;s++)this.expandByObject(r[s],t);return this}containsPoint(e){return e.x>=this.min.x&&e.x<=this.max.x&&e.y>=this.min.y&&e.y<=this.max.y&&e.z>=this.min.z&&e.z<=this.max.z}containsBox(e){return this.min.x<=e.min.x&&e.max.x<=this.max.x&&this.min.y<=e.min.y&&e.max.y<=this.max.y&&this.min.z<=e.min.z&&e.max.z<=this.max.z}getParameter(e,t){return t.set((e.x-this.min.x)/(this.max.x-this.min.x),(e.y-this.min.y)/(this.max.y-this.min.y),(e.z-this.min.z)/(this.max.z-this.min.z))}intersectsBox(e){return e.max.x>=this.min.x&&e.min.x<=this.max.x&&e.max.y>=this.min.y&&e.min.y<=this.max.y&&e.max.z>=this.min.z&&e.min.z<=this.max.z}intersectsSphere(e){return this.clampPoint(e.center,Ui),Ui.distanceToSquared(e.center)<=e.radius*e.radius}intersectsPlane(e){let t,n;return e.normal.x>0?(t=e.normal.x*this.min.x,n=e.normal.x*this.max.x):(t=e.normal.x*this.max.x,n=e.normal.x*this.min.x),e.normal.y>0?(t+=e.normal.y*this.min.y,n+=e.normal.y*this.max.y):(t+=e.normal.y*this.max.y,n+=e.normal.y*this.min.y),e.normal.z>0?(t+=e.normal.z*this.min.z,n+=e.normal.z*this.max.z):(t+=e.normal.z*this.max.z,n+=e.normal.z*this.min.z),t<=-e.constant&&n>=-e.constant}intersectsTriangle(e){if(this.isEmpty())return!1;this.getCenter(Bo),Va.subVectors(this.max,Bo),Ws.subVectors(e.a,Bo),Xs.subVectors(e.b,Bo),qs.subVectors(e.c,Bo),Br.subVectors(Xs,Ws),zr.subVectors(qs,Xs),ss.subVectors(Ws,qs);let t=[0,-Br.z,Br.y,0,-zr.z,zr.y,0,-ss.z,ss.y,Br.z,0,-Br.x,zr.z,0,-zr.x,ss.z,0,-ss.x,-Br.y,Br.x,0,-zr.y,zr.x,0,-ss.y,ss.x,0];return!Du(t,Ws,Xs,qs,Va)||(t=[1,0,0,0,1,0,0,0,1],!Du(t,Ws,Xs,qs,Va))?!1:(Wa.crossVectors(Br,zr),t=[Wa.x,Wa.y,Wa.z],Du(t,Ws,Xs,qs,Va))}clampPoint(e,t){return t.copy(e).clamp(this.min,this.max)}distanceToPoint(e){return this.clampPoint(e,Ui).distanceTo(e)}getBoundingSphere(e){return this.isEmpty()?e.makeEmpty():(this.getCenter(e.center),e.radius=this.getSize(Ui).length()*.5),e}intersect(e){return this.min.max(e.min),this.max.min(e.max),this.isEmpty()&&this.makeEmpty(),this}union(e){return this.min.min(e.min),this.max.max(e.max),this}applyMatrix4(e){return this.isEmpty()?this:(vr[0].set(this.min.x,this.min.y,this.min.z).applyMatrix4(e),vr[1].set(this.min.x,this.min.y,this.max.z).applyMatrix4(e),vr[2].set(this.min.x,this.max.y,this.min.z).applyMatrix4(e),vr[3].set(this.min.x,this.max.y,this.max.z).applyMatrix4(e),vr[4].set(this.max.x,this.min.y,this.min.z).applyMatrix4(e),vr[5].set(this.max.x,this.min.y,this.max.z).applyMatrix4(e),vr[6].set(this.max.x,this.max.y,this.min.z).applyMatrix4(e),vr[7].set(this.max.x,this.max.y,this.max.z).applyMatrix4(e),this.setFromPoints(vr),this)}translate(e){return this.min.add(e),this.max.add(e),this}equals(e){return e.min.equals(this.min)&&e.max.equals(this.max)}toJSON(){return{min:this.min.toArray(),max:this.max.toArray()}}fromJSON(e){return this.min.fromArray(e.min),this.max.fromArray(e.max),this}}const vr=[new X,new X,new X,new X,new X,new X,new X,new X],Ui=new X,Ga=new cr,Ws=new X,Xs=new X,qs=new X,Br=new X,zr=new X,ss=new X,Bo=new X,Va=new X,Wa=new X,os=new X;function Du(i,e,t,n,r){for(let s=0,o=i.length-3;s<=o;s+=3){os.fromArray(i,s);const a=r.x*Math.abs(os.x)+r.y*Math.abs(os.y)+r.z*Math.abs(os.z),c=e.dot(os),l=t.dot(os),h=n.dot(os);if(Math.max(-Math.max(c,l,h),Math.min(c,l,h))>a)return!1}return!0}const yn=new X,Xa=new nt;let QS=0;class Ci extends es{constructor(e,t,n=!1){if(super(),Array.isArray(e))throw new TypeError("THREE.BufferAttribute: array should be a Typed Array.");this.isBufferAttribute=!0,Object.defineProperty(this,"id",{value:QS++}),this.name="",this.array=e,this.itemSize=t,this.count=e!==void 0?e.length/t:0,this.normalized=n,this.usage=s0,this.updateRanges=[],this.gpuType=zi,this.version=0,this._normalizationScale=e!==void 0?gc(e):void 0}onUploadCallback(){}set needsUpdate(e){e===!0&&this.version++}setUsage(e){return this.usage=e,this}addUpdateRange(e,t){this.updateRanges.push({start:e,count:t})}clearUpdateRanges(){this.updateRanges.length=0}copy(e){return this.name=e.name,this.array=new e.array.constructor(e.array),this.itemSize=e.itemSize,this.count=e.count,this.normalized=e.normalized,this.usage=e.usage,this.gpuType=e.gpuType,this._normalizationScale=e._normalizationScale,this}copyAt(e,t,n){e*=this.itemSize,n*=t.itemSize;for(let r=0,s=this.itemSize;r<s;r++)this.array[e+r]=t.array[n+r];return this}copyArray(e){return this.array.set(e),this}applyMatrix3(e){if(this.itemSize===2)for(let t=0,n=this.count;t<n;t++)Xa.fromBufferAttribute(this,t),Xa.applyMatrix3(e),this.setXY(t,Xa.x,Xa.y);else if(this.itemSize===3)for(let t=0,n=this.count;t<n;t++)yn.fromBufferAttribute(this,t),yn.applyMatrix3(e),this.setXYZ(t,yn.x,yn.y,yn.z);return this}applyMatrix4(e){for(let t=0,n=this.count;t<n;t++)yn.fromBufferAttribute(this,t),yn.applyMatrix4(e),this.setXYZ(t,yn.x,yn.y,yn.z);return this}applyNormalMatrix(e){for(let t=0,n=this.count;t<n;t++)yn.fromBufferAttribute(this,t),yn.applyNormalMatrix(e),this.setXYZ(t,yn.x,yn.y,yn.z);return this}transformDirection(e){for(let t=0,n=this.count;t<n;t++)yn.fromBufferAttribute(this,t),yn.transformDirection(e),this.setXYZ(t,yn.x,yn.y,yn.z);return this}set(e,t=0){return this.array.set(e,t),this}getComponent(e,t){let n=this.array[e*this.itemSize+t];return this.normalized&&(n=this._denormalize(n)),n}setComponent(e,t,n){return this.normalized&&(n=this._normalize(n)),this.array[e*this.itemSize+t]=n,this}getX(e){let t=this.array[e*this.itemSize];return this.normalized&&(t=this._denormalize(t)),t}setX(e,t){return this.normalized&&(t=this._normalize(t)),this.array[e*this.itemSize]=t,this}getY(e){let t=this.array[e*this.itemSize+1];return this.normalized&&(t=this._denormalize(t)),t}setY(e,t){return this.normalized&&(t=this._normalize(t)),this.array[e*this.itemSize+1]=t,this}getZ(e){let t=this.array[e*this.itemSize+2];return this.normalized&&(t=this._denormalize(t)),t}setZ(e,t){return this.normalized&&(t=this._normalize(t)),this.array[e*this.itemSize+2]=t,this}getW(e){let t=this.array[e*this.itemSize+3];return this.normalized&&(t=this._denormalize(t)),t}setW(e,t){return this.normalized&&(t=this._normalize(t)),this.array[e*this.itemSize+3]=t,this}setXY(e,t,n){return e*=this.itemSize,this.normalized&&(t=this._normalize(t),n=this._normalize(n)),this.array[e+0]=t,this.array[e+1]=n,this}setXYZ(e,t,n,r){return e*=this.itemSize,this.normalized&&(t=this._normalize(t),n=this._normalize(n),r=this._normalize(r)),this.array[e+0]=t,this.array[e+1]=n,this.array[e+2]=r,this}setXYZW(e,t,n,r,s){return e*=this.itemSize,this.normalized&&(t=this._normalize(t),n=this._normalize(n),r=this._normalize(r),s=this._normalize(s)),this.array[e+0]=t,this.array[e+1]=n,this.array[e+2]=r,this.array[e+3]=s,this}onUpload(e){return this.onUploadCallback=e,this}clone(){return new this.constructor(this.array,this.itemSize).copy(this)}toJSON(){const e={itemSize:this.itemSize,type:this.array.constructor.name,array:Array.from(this.array),normalized:this.normalized};return e.name=this.name,e.usage=this.usage,e.gpuType=this.gpuType,e}dispose(){this.dispatchEvent({type:"dispose"})}_denormalize(e){const t=this._normalizationScale;return t!==void 0?Math.max(e/t,-1):Gf(e,this.array)}_normalize(e){const t=this._normalizationScale;return t!==void 0?Math.round(e*t):Vf(e,this.array)}}class h0 extends Ci{constructor(e,t,n){super(new Uint16Array(e),t,n)}}class f0 extends Ci{constructor(e,t,n){super(new Uint32Array(e),t,n)}}class Mt extends Ci{constructor(e,t,n){super(new Float32Array(e),t,n)}}const eM=new cr,zo=new X,Iu=new X;class Rr{constructor(e=new X,t=-1){this.isSphere=!0,this.center=e,this.radius=t}set(e,t){return this.center.copy(e),this.radius=t,this}setFromPoints(e,t){const n=this.center;t!==void 0?n.copy(t):eM.setFromPoints(e).getCenter(n);let r=0;for(let s=0,o=e.length;s<o;s++)r=Math.max(r,n.distanceToSquared(e[s]));return this.radius=Math.sqrt(r),this}copy(e){return this.center.copy(e.center),this.radius=e.radius,this}isEmpty(){return this.radius<0}makeEmpty(){return this.center.set(0,0,0),this.radius=-1,this}containsPoint(e){return e.distanceToSquared(this.center)<=this.radius*this.radius}distanceToPoint(e){return e.distanceTo(this.center)-this.radius}intersectsSphere(e){const t=this.radius+e.radius;return e.center.distanceToSquared(this.center)<=t*t}intersectsBox(e){return e.intersectsSphere(this)}intersectsPlane(e){return Math.abs(e.distanceToPoint(this.center))<=this.radius}clampPoint(e,t){const n=this.center.distanceToSquared(e);return t.copy(e),n>this.radius*this.radius&&(t.sub(this.center).normalize(),t.multiplyScalar(this.radius).add(this.center)),t}getBoundingBox(e){return this.isEmpty()?(e.makeEmpty(),e):(e.set(this.center,this.center),e.expandByScalar(this.radius),e)}applyMatrix4(e){return this.center.applyMatrix4(e),this.radius=this.radius*e.getMaxScaleOnAxis(),this}translate(e){return this.center.add(e),this}expandByPoint(e){if(this.isEmpty())return this.center.copy(e),this.radius=0,this;zo.subVectors(e,this.center);const t=zo.lengthSq();if(t>this.radius*this.radius){const n=Math.sqrt(t),r=(n-this.radius)*.5;this.center.addScaledVector(zo,r/n),this.radius+=r}return this}union(e){return e.isEmpty()?this:this.isEmpty()?(this.copy(e),this):(this.center.equals(e.center)===!0?this.radius=Math.max(this.radius,e.radius):(Iu.subVectors(e.center,this.center).setLength(e.radius),this.expandByPoint(zo.copy(e.center).add(Iu)),this.expandByPoint(zo.copy(e.center).sub(Iu))),this)}equals(e){return e.center.equals(this.center)&&e.radius===this.radius}clone(){return new this.constructor().copy(this)}toJSON(){return{radius:this.radius,center:this.center.toArray()}}fromJSON(e){return this.radius=e.radius,this.center.fromArray(e.center),this}}let tM=0;const bi=new yt,Nu=new fn,Ys=new X,gi=new cr,Ho=new cr,Nn=new X;class hn extends es{constructor(){super(),this.isBufferGeometry=!0,Object.defineProperty(this,"id",{value:tM++}),this.uuid=ts(),this.name="",this.type="BufferGeometry",this.index=null,this.indirect=null,this.indirectOffset=0,this.attributes={},this.morphAttributes={},this.morphTargetsRelative=!1,this.groups=[],this.boundingBox=null,this.boundingSphere=null,this.drawRange={start:0,count:1/0},this.userData={},this._transformed=!1}getIndex(){return this.index}setIndex(e){return Array.isArray(e)?this.index=new(yS(e)?f0:h0)(e,1):this.index=e,this}setIndirect(e,t=0){return this.indirect=e,this.indirectOffset=t,this}getIndirect(){return this.indirect}getAttribute(e){return this.attributes[e]}setAttribute(e,t){return this.attributes[e]=t,this}deleteAttribute(e){return delete this.attributes[e],this}hasAttribute(e){return this.attributes[e]!==void 0}addGroup(e,t,n=0){this.groups.push({start:e,count:t,materialIndex:n})}clearGroups(){this.groups=[]}setDrawRange(e,t){this.drawRange.start=e,this.drawRange.count=t}applyMatrix4(e){const t=this.attributes.position;t!==void 0&&(t.applyMatrix4(e),t.needsUpdate=!0);const n=this.attributes.normal;if(n!==void 0){const s=new at().getNormalMatrix(e);n.applyNormalMatrix(s),n.needsUpdate=!0}const r=this.attributes.tangent;return r!==void 0&&(r.transformDirection(e),r.needsUpdate=!0),this.boundingBox!==null&&this.computeBoundingBox(),this.boundingSphere!==null&&this.computeBoundingSphere(),this._transformed=!0,this}applyQuaternion(e){return bi.makeRotationFromQuaternion(e),this.applyMatrix4(bi),this}rotateX(e){return bi.makeRotationX(e),this.applyMatrix4(bi),this}rotateY(e){return bi.makeRotationY(e),this.applyMatrix4(bi),this}rotateZ(e){return bi.makeRotationZ(e),this.applyMatrix4(bi),this}translate(e,t,n){return bi.makeTranslation(e,t,n),this.applyMatrix4(bi),this}scale(e,t,n){return bi.makeScale(e,t,n),this.applyMatrix4(bi),this}lookAt(e){return Nu.lookAt(e),Nu.updateMatrix(),this.applyMatrix4(Nu.matrix),this}center(){return this.computeBoundingBox(),this.boundingBox.getCenter(Ys).negate(),this.translate(Ys.x,Ys.y,Ys.z),this}setFromPoints(e){const t=this.getAttribute("position");if(t===void 0){const n=[];for(let r=0,s=e.length;r<s;r++){const o=e[r];n.push(o.x,o.y,o.z||0)}this.setAttribute("position",new Mt(n,3))}else{const n=Math.min(e.length,t.count);for(let r=0;r<n;r++){const s=e[r];t.setXYZ(r,s.x,s.y,s.z||0)}e.length>t.count&&Qe("BufferGeometry: Buffer size too small for points data. Use .dispose() and create a new geometry."),t.needsUpdate=!0}return this}computeBoundingBox(){this.boundingBox===null&&(this.boundingBox=new cr);const e=this.attributes.position,t=this.morphAttributes.position;if(e&&e.isGLBufferAttribute){wt("BufferGeometry.computeBoundingBox(): GLBufferAttribute requires a manual bounding box.",this),this.boundingBox.set(new X(-1/0,-1/0,-1/0),new X(1/0,1/0,1/0));return}if(e!==void 0){if(this.boundingBox.setFromBufferAttribute(e),t)for(let n=0,r=t.length;n<r;n++){const s=t[n];gi.setFromBufferAttribute(s),this.morphTargetsRelative?(Nn.addVectors(this.boundingBox.min,gi.min),this.boundingBox.expandByPoint(Nn),Nn.addVectors(this.boundingBox.max,gi.max),this.boundingBox.expandByPoint(Nn)):(this.boundingBox.expandByPoint(gi.min),this.boundingBox.expandByPoint(gi.max))}}else this.boundingBox.makeEmpty();(isNaN(this.boundingBox.min.x)||isNaN(this.boundingBox.min.y)||isNaN(this.boundingBox.min.z))&&wt('BufferGeometry.computeBoundingBox(): Computed min/max have NaN values. The "position" attribute is likely to have NaN values.',this)}computeBoundingSphere(){this.boundingSphere===null&&(this.boundingSphere=new Rr);const e=this.attributes.position,t=this.morphAttributes.position;if(e&&e.isGLBufferAttribute){wt("BufferGeometry.computeBoundingSphere(): GLBufferAttribute requires a manual bounding sphere.",this),this.boundingSphere.set(new X,1/0);return}if(e){const n=this.boundingSphere.center;if(gi.setFromBufferAttribute(e),t)for(let s=0,o=t.length;s<o;s++){const a=t[s];Ho.setFromBufferAttribute(a),this.morphTargetsRelative?(Nn.addVectors(gi.min,Ho.min),gi.expandByPoint(Nn),Nn.addVectors(gi.max,Ho.max),gi.expandByPoint(Nn)):(gi.expandByPoint(Ho.min),gi.expandByPoint(Ho.max))}gi.getCenter(n);let r=0;for(let s=0,o=e.count;s<o;s++)Nn.fromBufferAttribute(e,s),r=Math.max(r,n.distanceToSquared(Nn));if(t)for(let s=0,o=t.length;s<o;s++){const a=t[s],c=this.morphTargetsRelative;for(let l=0,h=a.count;l<h;l++)Nn.fromBufferAttribute(a,l),c&&(Ys.fromBufferAttribute(e,l),Nn.add(Ys)),r=Math.max(r,n.distanceToSquared(Nn))}this.boundingSphere.radius=Math.sqrt(r),isNaN(this.boundingSphere.radius)&&wt('BufferGeometry.computeBoundingSphere(): Computed radius is NaN. The "position" attribute is likely to have NaN values.',this)}}computeTangents(){const e=this.index,t=this.attributes;if(e===null||t.position===void 0||t.normal===void 0||t.uv===void 0){wt("BufferGeometry: .computeTangents() failed. Missing required attributes (index, position, normal or uv)");return}const n=t.position,r=t.normal,s=t.uv;let o=this.getAttribute("tangent");(o===void 0||o.count!==n.count)&&(o=new Ci(new Float32Array(4*n.count),4),this.setAttribute("tangent",o));const a=[],c=[],l=new Uint8Array(n.count);for(let O=0;O<n.count;O++)a[O]=new X,c[O]=new X;const h=new X,d=new X,f=new X,p=new nt,_=new nt,b=new nt,g=new X,v=new X;function S(O,D,F){l[O]=l[D]=l[F]=1,h.fromBufferAttribute(n,O),d.fromBufferAttribute(n,D),f.fromBufferAttribute(n,F),p.fromBufferAttribute(s,O),_.fromBufferAttribute(s,D),b.fromBufferAttribute(s,F),d.sub(h),f.sub(h),_.sub(p),b.sub(p);const V=1/(_.x*b.y-b.x*_.y);isFinite(V)&&(g.copy(d).multiplyScalar(b.y).addScaledVector(f,-_.y).multiplyScalar(V),v.copy(f).multiplyScalar(_.x).addScaledVector(d,-b.x).multiplyScalar(V),a[O].add(g),a[D].add(g),a[F].add(g),c[O].add(v),c[D].add(v),c[F].add(v))}let M=this.groups;M.length===0&&(M=[{start:0,count:e.count}]);for(let O=0,D=M.length;O<D;++O){const F=M[O],V=F.start,J=F.count;for(let k=V,q=V+J;k<q;k+=3)S(e.getX(k+0),e.getX(k+1),e.getX(k+2))}const E=new X,C=new X,A=new X,m=new X;function T(O){A.fromBufferAttribute(r,O),m.copy(A);const D=a[O];E.copy(D),E.sub(A.multiplyScalar(A.dot(D))).normalize(),C.crossVectors(m,D);const V=C.dot(c[O])<0?-1:1;o.setXYZW(O,E.x,E.y,E.z,V)}for(let O=0,D=n.count;O<D;++O)l[O]&&T(O);this._transformed=!0}computeVertexNormals(){const e=this.index,t=this.getAttribute("position");if(t!==void 0){let n=this.getAttribute("normal");if(n===void 0||n.count!==t.count)n=new Ci(new Float32Array(t.count*3),3),this.setAttribute("normal",n);else for(let f=0,p=n.count;f<p;f++)n.setXYZ(f,0,0,0);const r=new X,s=new X,o=new X,a=new X,c=new X,l=new X,h=new X,d=new X;if(e)for(let f=0,p=e.count;f<p;f+=3){const _=e.getX(f+0),b=e.getX(f+1),g=e.getX(f+2);r.fromBufferAttribute(t,_),s.fromBufferAttribute(t,b),o.fromBufferAttribute(t,g),h.subVectors(o,s),d.subVectors(r,s),h.cross(d),a.fromBufferAttribute(n,_),c.fromBufferAttribute(n,b),l.fromBufferAttribute(n,g),a.add(h),c.add(h),l.add(h),n.setXYZ(_,a.x,a.y,a.z),n.setXYZ(b,c.x,c.y,c.z),n.setXYZ(g,l.x,l.y,l.z)}else for(let f=0,p=t.count;f<p;f+=3)r.fromBufferAttribute(t,f+0),s.fromBufferAttribute(t,f+1),o.fromBufferAttribute(t,f+2),h.subVectors(o,s),d.subVectors(r,s),h.cross(d),n.setXYZ(f+0,h.x,h.y,h.z),n.setXYZ(f+1,h.x,h.y,h.z),n.setXYZ(f+2,h.x,h.y,h.z);this.normalizeNormals(),n.needsUpdate=!0}}normalizeNormals(){const e=this.attributes.normal;for(let t=0,n=e.count;t<n;t++)Nn.fromBufferAttribute(e,t),Nn.normalize(),e.setXYZ(t,Nn.x,Nn.y,Nn.z)}toNonIndexed(){function e(a,c){const l=a.array,h=a.itemSize,d=a.normalized,f=new l.constructor(c.length*h);let p=0,_=0;for(let b=0,g=c.length;b<g;b++){a.isInterleavedBufferAttribute?p=c[b]*a.data.stride+a.offset:p=c[b]*h;for(let v=0;v<h;v++)f[_++]=l[p++]}return new Ci(f,h,d)}if(this.index===null)return Qe("BufferGeometry.toNonIndexed(): BufferGeometry is already non-indexed."),this;const t=new hn,n=this.index.array,r=this.attributes;for(const a in r){const c=r[a],l=e(c,n);t.setAttribute(a,l)}const s=this.morphAttributes;for(const a in s){const c=[],l=s[a];for(let h=0,d=l.length;h<d;h++){const f=l[h],p=e(f,n);c.push(p)}t.morphAttributes[a]=c}t.morphTargetsRelative=this.morphTargetsRelative;const o=this.groups;for(let a=0,c=o.length;a<c;a++){const l=o[a];t.addGroup(l.start,l.count,l.materialIndex)}return t}toJSON(){const e={metadata:{version:4.7,type:"BufferGeometry",generator:"BufferGeometry.toJSON"}};if(e.uuid=this.uuid,e.type=this.parameters!==void 0&&this._transformed===!0?"BufferGeometry":this.type,e.name=this.name,Object.keys(this.userData).length>0&&(e.userData=this.userData),this.parameters!==void 0&&this._transformed!==!0){const c=this.parameters;for(const l in c)c[l]!==void 0&&(e[l]=c[l]);return e}e.data={attributes:{}};const t=this.index;t!==null&&(e.data.index={type:t.array.constructor.name,array:Array.prototype.slice.call(t.array)});const n=this.attributes;for(const c in n){const l=n[c];e.data.attributes[c]=l.toJSON(e.data)}const r={};let s=!1;for(const c in this.morphAttributes){const l=this.morphAttributes[c],h=[];for(let d=0,f=l.length;d<f;d++){const p=l[d];h.push(p.toJSON(e.data))}h.length>0&&(r[c]=h,s=!0)}s&&(e.data.morphAttributes=r,e.data.morphTargetsRelative=this.morphTargetsRelative);const o=this.groups;o.length>0&&(e.data.groups=JSON.parse(JSON.stringify(o)));const a=this.boundingSphere;return a!==null&&(e.data.boundingSphere=a.toJSON()),e}clone(){return new this.constructor().copy(this)}copy(e){this.index=null,this.attributes={},this.morphAttributes={},this.groups=[],this.boundingBox=null,this.boundingSphere=null;const t={};this.name=e.name;const n=e.index;n!==null&&this.setIndex(n.clone());const r=e.attributes;for(const l in r){const h=r[l];this.setAttribute(l,h.clone(t))}const s=e.morphAttributes;for(const l in s){const h=[],d=s[l];for(let f=0,p=d.length;f<p;f++)h.push(d[f].clone(t));this.morphAttributes[l]=h}this.morphTargetsRelative=e.morphTargetsRelative;const o=e.groups;for(let l=0,h=o.length;l<h;l++){const d=o[l];this.addGroup(d.start,d.count,d.materialIndex)}const a=e.boundingBox;a!==null&&(this.boundingBox=a.clone());const c=e.boundingSphere;return c!==null&&(this.boundingSphere=c.clone()),this.drawRange.start=e.drawRange.start,this.drawRange.count=e.drawRange.count,this.userData=e.userData,this._transformed=e._transformed,this}dispose(){this.dispatchEvent({type:"dispose"})}}class nM{constructor(e,t){this.isInterleavedBuffer=!0,this.array=e,this.stride=t,this.count=e!==void 0?e.length/t:0,this.usage=s0,this.updateRanges=[],this.version=0,this.uuid=ts()}onUploadCallback(){}set needsUpdate(e){e===!0&&this.version++}setUsage(e){return this.usage=e,this}addUpdateRange(e,t){this.updateRanges.push({start:e,count:t})}clearUpdateRanges(){this.updateRanges.length=0}copy(e){return this.array=new e.array.constructor(e.array),this.count=e.count,this.stride=e.stride,this.usage=e.usage,this}copyAt(e,t,n){e*=this.stride,n*=t.stride;for(let r=0,s=this.stride;r<s;r++)this.array[e+r]=t.array[n+r];return this}set(e,t=0){return this.array.set(e,t),this}clone(e){e.arrayBuffers===void 0&&(e.arrayBuffers={});const t=cm(this.array);e.arrayBuffers[t]===void 0&&(e.arrayBuffers[t]=this.array.slice(0).buffer);const n=new this.array.constructor(e.arrayBuffers[t]),r=new this.constructor(n,this.stride);return r.setUsage(this.usage),r}onUpload(e){return this.onUploadCallback=e,this}toJSON(e){e.arrayBuffers===void 0&&(e.arrayBuffers={});const t=cm(this.array);e.arrayBuffers[t]===void 0&&(e.arrayBuffers[t]=Array.from(new Uint32Array(this.array.slice(0).buffer)));const n={uuid:this.uuid,buffer:t,type:this.array.constructor.name,stride:this.stride};return n.usage=this.usage,n}}function cm(i){return i.buffer._uuid===void 0&&(i.buffer._uuid=ts()),i.byteOffset===0&&i.byteLength===i.buffer.byteLength?i.buffer._uuid:i.buffer._uuid+":"+i.byteOffset+":"+i.byteLength}const Qn=new X;class Kr{constructor(e,t,n,r=!1){this.isInterleavedBufferAttribute=!0,this.name="",this.data=e,this.itemSize=t,this.offset=n,this.normalized=r,this._normalizationScale=e!==void 0?gc(e.array):void 0}get count(){return this.data.count}get array(){return this.data.array}set needsUpdate(e){this.data.needsUpdate=e}applyMatrix4(e){for(let t=0,n=this.data.count;t<n;t++)Qn.fromBufferAttribute(this,t),Qn.applyMatrix4(e),this.setXYZ(t,Qn.x,Qn.y,Qn.z);return this}applyNormalMatrix(e){for(let t=0,n=this.count;t<n;t++)Qn.fromBufferAttribute(this,t),Qn.applyNormalMatrix(e),this.setXYZ(t,Qn.x,Qn.y,Qn.z);return this}transformDirection(e){for(let t=0,n=this.count;t<n;t++)Qn.fromBufferAttribute(this,t),Qn.transformDirection(e),this.setXYZ(t,Qn.x,Qn.y,Qn.z);return this}getComponent(e,t){let n=this.array[e*this.data.stride+this.offset+t];return this.normalized&&(n=this._denormalize(n)),n}setComponent(e,t,n){return this.normalized&&(n=this._normalize(n)),this.data.array[e*this.data.stride+this.offset+t]=n,this}setX(e,t){return this.normalized&&(t=this._normalize(t)),this.data.array[e*this.data.stride+this.offset]=t,this}setY(e,t){return this.normalized&&(t=this._normalize(t)),this.data.array[e*this.data.stride+this.offset+1]=t,this}setZ(e,t){return this.normalized&&(t=this._normalize(t)),this.data.array[e*this.data.stride+this.offset+2]=t,this}setW(e,t){return this.normalized&&(t=this._normalize(t)),this.data.array[e*this.data.stride+this.offset+3]=t,this}getX(e){let t=this.data.array[e*this.data.stride+this.offset];return this.normalized&&(t=this._denormalize(t)),t}getY(e){let t=this.data.array[e*this.data.stride+this.offset+1];return this.normalized&&(t=this._denormalize(t)),t}getZ(e){let t=this.data.array[e*this.data.stride+this.offset+2];return this.normalized&&(t=this._denormalize(t)),t}getW(e){let t=this.data.array[e*this.data.stride+this.offset+3];return this.normalized&&(t=this._denormalize(t)),t}setXY(e,t,n){return e=e*this.data.stride+this.offset,this.normalized&&(t=this._normalize(t),n=this._normalize(n)),this.data.array[e+0]=t,this.data.array[e+1]=n,this}setXYZ(e,t,n,r){return e=e*this.data.stride+this.offset,this.normalized&&(t=this._normalize(t),n=this._normalize(n),r=this._normalize(r)),this.data.array[e+0]=t,this.data.array[e+1]=n,this.data.array[e+2]=r,this}setXYZW(e,t,n,r,s){return e=e*this.data.stride+this.offset,this.normalized&&(t=this._normalize(t),n=this._normalize(n),r=this._normalize(r),s=this._normalize(s)),this.data.array[e+0]=t,this.data.array[e+1]=n,this.data.array[e+2]=r,this.data.array[e+3]=s,this}clone(e){if(e===void 0){Ql("InterleavedBufferAttribute.clone(): Cloning an interleaved buffer attribute will de-interleave buffer data.");const t=[];for(let n=0;n<this.count;n++){const r=n*this.data.stride+this.offset;for(let s=0;s<this.itemSize;s++)t.push(this.data.array[r+s])}return new Ci(new this.array.constructor(t),this.itemSize,this.normalized)}else return e.interleavedBuffers===void 0&&(e.interleavedBuffers={}),e.interleavedBuffers[this.data.uuid]===void 0&&(e.interleavedBuffers[this.data.uuid]=this.data.clone(e)),new Kr(e.interleavedBuffers[this.data.uuid],this.itemSize,this.offset,this.normalized)}toJSON(e){if(e===void 0){Ql("InterleavedBufferAttribute.toJSON(): Serializing an interleaved buffer attribute will de-interleave buffer data.");const t=[];for(let n=0;n<this.count;n++){const r=n*this.data.stride+this.offset;for(let s=0;s<this.itemSize;s++)t.push(this.data.array[r+s])}return{itemSize:this.itemSize,type:this.array.constructor.name,array:t,normalized:this.normalized}}else return e.interleavedBuffers===void 0&&(e.interleavedBuffers={}),e.interleavedBuffers[this.data.uuid]===void 0&&(e.interleavedBuffers[this.data.uuid]=this.data.toJSON(e)),{isInterleavedBufferAttribute:!0,itemSize:this.itemSize,data:this.data.uuid,offset:this.offset,normalized:this.normalized}}_denormalize(e){const t=this._normalizationScale;return t!==void 0?Math.max(e/t,-1):Gf(e,this.data.array)}_normalize(e){const t=this._normalizationScale;return t!==void 0?Math.round(e*t):Vf(e,this.data.array)}}const Uu=new X,iM=new X,rM=new at;class yr{constructor(e=new X(1,0,0),t=0){this.isPlane=!0,this.normal=e,this.constant=t}set(e,t){return this.normal.copy(e),this.constant=t,this}setComponents(e,t,n,r){return this.normal.set(e,t,n),this.constant=r,this}setFromNormalAndCoplanarPoint(e,t){return this.normal.copy(e),this.constant=-t.dot(this.normal),this}setFromCoplanarPoints(e,t,n){const r=Uu.subVectors(n,t).cross(iM.subVectors(e,t)).normalize();return this.setFromNormalAndCoplanarPoint(r,e),this}copy(e){return this.normal.copy(e.normal),this.constant=e.constant,this}normalize(){const e=1/this.normal.length();return this.normal.multiplyScalar(e),this.constant*=e,this}negate(){return this.constant*=-1,this.normal.negate(),this}distanceToPoint(e){return this.normal.dot(e)+this.constant}distanceToSphere(e){return this.distanceToPoint(e.center)-e.radius}projectPoint(e,t){return t.copy(e).addScaledVector(this.normal,-this.distanceToPoint(e))}intersectLine(e,t,n=!0){const r=e.delta(Uu),s=this.normal.dot(r);if(s===0)return this.distanceToPoint(e.start)===0?t.copy(e.start):null;const o=-(e.start.dot(this.normal)+this.constant)/s;return n===!0&&(o<0||o>1)?null:t.copy(e.start).addScaledVector(r,o)}intersectsLine(e){const t=this.distanceToPoint(e.start),n=this.distanceToPoint(e.end);return t<0&&n>0||n<0&&t>0}intersectsBox(e){return e.intersectsPlane(this)}intersectsSphere(e){return e.intersectsPlane(this)}coplanarPoint(e){return e.copy(this.normal).multiplyScalar(-this.constant)}applyMatrix4(e,t){const n=t||rM.getNormalMatrix(e),r=this.coplanarPoint(Uu).applyMatrix4(e),s=this.normal.applyMatrix3(n).normalize();return this.constant=-r.dot(s),this}translate(e){return this.constant-=e.dot(this.normal),this}equals(e){return e.normal.equals(this.normal)&&e.constant===this.constant}clone(){return new this.constructor().copy(this)}toJSON(){return{normal:this.normal.toArray(),constant:this.constant}}fromJSON(e){return this.normal.fromArray(e.normal),this.constant=e.constant,this}}let sM=0;class Es extends es{constructor(){super(),this.isMaterial=!0,Object.defineProperty(this,"id",{value:sM++}),this.uuid=ts(),this.name="",this.type="Material",this.blending=la,this.side=Ss,this.vertexColors=!1,this.opacity=1,this.transparent=!1,this.alphaHash=!1,this.blendSrc=z_,this.blendDst=H_,this.blendEquation=no,this.blendSrcAlpha=null,this.blendDstAlpha=null,this.blendEquationAlpha=null,this.blendColor=new ht(0,0,0),this.blendAlpha=0,this.depthFunc=da,this.depthTest=!0,this.depthWrite=!0,this.stencilWriteMask=255,this.stencilFunc=pS,this.stencilRef=0,this.stencilFuncMask=255,this.stencilFail=_u,this.stencilZFail=_u,this.stencilZPass=_u,this.stencilWrite=!1,this.clippingPlanes=null,this.clipIntersection=!1,this.clipShadows=!1,this.shadowSide=null,this.colorWrite=!0,this.precision=null,this.polygonOffset=!1,this.polygonOffsetFactor=0,this.polygonOffsetUnits=0,this.dithering=!1,this.alphaToCoverage=!1,this.premultipliedAlpha=!1,this.forceSinglePass=!1,this.allowOverride=!0,this.visible=!0,this.toneMapped=!0,this.userData={},this.version=0,this._alphaTest=0}get alphaTest(){return this._alphaTest}set alphaTest(e){this._alphaTest>0!=e>0&&this.version++,this._alphaTest=e}onBeforeRender(){}onBeforeCompile(){}customProgramCacheKey(){return this.onBeforeCompile.toString()}setValues(e){if(e!==void 0)for(const t in e){const n=e[t];if(n===void 0){Qe(`Material: parameter '${t}' has value of undefined.`);continue}const r=this[t];if(r===void 0){Qe(`Material: '${t}' is not a property of THREE.${this.type}.`);continue}r&&r.isColor?r.set(n):r&&r.isVector2&&n&&n.isVector2||r&&r.isEuler&&n&&n.isEuler||r&&r.isVector3&&n&&n.isVector3?r.copy(n):this[t]=n}}toJSON(e){const t=e===void 0||typeof e=="string";t&&(e={textures:{},images:{}});const n={metadata:{version:4.7,type:"Material",generator:"Material.toJSON"}};n.uuid=this.uuid,n.type=this.type,n.blending=this.blending,n.side=this.side,n.shadowSide=this.shadowSide,n.vertexColors=this.vertexColors,n.opacity=this.opacity,n.transparent=this.transparent,n.blendSrc=this.blendSrc,n.blendDst=this.blendDst,n.blendEquation=this.blendEquation,n.blendSrcAlpha=this.blendSrcAlpha,n.blendDstAlpha=this.blendDstAlpha,n.blendEquationAlpha=this.blendEquationAlpha,n.blendColor=this.blendColor.getHex(),n.blendAlpha=this.blendAlpha,n.depthFunc=this.depthFunc,n.depthTest=this.depthTest,n.depthWrite=this.depthWrite,n.colorWrite=this.colorWrite,n.clipIntersection=this.clipIntersection,n.clipShadows=this.clipShadows,n.stencilWriteMask=this.stencilWriteMask,n.stencilFunc=this.stencilFunc,n.stencilRef=this.stencilRef,n.stencilFuncMask=this.stencilFuncMask,n.stencilFail=this.stencilFail,n.stencilZFail=this.stencilZFail,n.stencilZPass=this.stencilZPass,n.stencilWrite=this.stencilWrite,n.polygonOffset=this.polygonOffset,n.polygonOffsetFactor=this.polygonOffsetFactor,n.polygonOffsetUnits=this.polygonOffsetUnits,n.dithering=this.dithering,n.alphaTest=this.alphaTest,n.alphaHash=this.alphaHash,n.alphaToCoverage=this.alphaToCoverage,n.premultipliedAlpha=this.premultipliedAlpha,n.forceSinglePass=this.forceSinglePass,n.allowOverride=this.allowOverride,n.visible=this.visible,n.toneMapped=this.toneMapped,n.name=this.name,this.color&&this.color.isColor&&(n.color=this.color.getHex()),this.roughness!==void 0&&(n.roughness=this.roughness),this.metalness!==void 0&&(n.metalness=this.metalness),this.sheen!==void 0&&(n.sheen=this.sheen),this.sheenColor&&this.sheenColor.isColor&&(n.sheenColor=this.sheenColor.getHex()),this.sheenRoughness!==void 0&&(n.sheenRoughness=this.sheenRoughness),this.emissive&&this.emissive.isColor&&(n.emissive=this.emissive.getHex()),this.emissiveIntensity!==void 0&&(n.emissiveIntensity=this.emissiveIntensity),this.specular&&this.specular.isColor&&(n.specular=this.specular.getHex()),this.specularIntensity!==void 0&&(n.specularIntensity=this.specularIntensity),this.specularColor&&this.specularColor.isColor&&(n.specularColor=this.specularColor.getHex()),this.shininess!==void 0&&(n.shininess=this.shininess),this.clearcoat!==void 0&&(n.clearcoat=this.clearcoat),this.clearcoatRoughness!==void 0&&(n.clearcoatRoughness=this.clearcoatRoughness),this.diffuseRoughness!==void 0&&(n.diffuseRoughness=this.diffuseRoughness),this.diffuseRoughnessMap&&this.diffuseRoughnessMap.isTexture&&(n.diffuseRoughnessMap=this.diffuseRoughnessMap.toJSON(e).uuid),this.clearcoatMap&&this.clearcoatMap.isTexture&&(n.clearcoatMap=this.clearcoatMap.toJSON(e).uuid),this.clearcoatRoughnessMap&&this.clearcoatRoughnessMap.isTexture&&(n.clearcoatRoughnessMap=this.clearcoatRoughnessMap.toJSON(e).uuid),this.clearcoatNormalMap&&this.clearcoatNormalMap.isTexture&&(n.clearcoatNormalMap=this.clearcoatNormalMap.toJSON(e).uuid,n.clearcoatNormalScale=this.clearcoatNormalScale.toArray()),this.sheenColorMap&&this.sheenColorMap.isTexture&&(n.sheenColorMap=this.sheenColorMap.toJSON(e).uuid),this.sheenRoughnessMap&&this.sheenRoughnessMap.isTexture&&(n.sheenRoughnessMap=this.sheenRoughnessMap.toJSON(e).uuid),this.dispersion!==void 0&&(n.dispersion=this.dispersion),this.retroreflectivity!==void 0&&(n.retroreflectivity=this.retroreflectivity),this.iridescence!==void 0&&(n.iridescence=this.iridescence),this.iridescenceIOR!==void 0&&(n.iridescenceIOR=this.iridescenceIOR),this.iridescenceThicknessMinimum!==void 0&&(n.iridescenceThicknessMinimum=this.iridescenceThicknessMinimum),this.iridescenceThicknessMaximum!==void 0&&(n.iridescenceThicknessMaximum=this.iridescenceThicknessMaximum),this.iridescenceMap&&this.iridescenceMap.isTexture&&(n.iridescenceMap=this.iridescenceMap.toJSON(e).uuid),this.iridescenceThicknessMap&&this.iridescenceThicknessMap.isTexture&&(n.iridescenceThicknessMap=this.iridescenceThicknessMap.toJSON(e).uuid),this.anisotropy!==void 0&&(n.anisotropy=this.anisotropy),this.anisotropyRotation!==void 0&&(n.anisotropyRotation=this.anisotropyRotation),this.anisotropyMap&&this.anisotropyMap.isTexture&&(n.anisotropyMap=this.anisotropyMap.toJSON(e).uuid),this.map&&this.map.isTexture&&(n.map=this.map.toJSON(e).uuid),this.matcap&&this.matcap.isTexture&&(n.matcap=this.matcap.toJSON(e).uuid),this.alphaMap&&this.alphaMap.isTexture&&(n.alphaMap=this.alphaMap.toJSON(e).uuid),this.lightMap&&this.lightMap.isTexture&&(n.lightMap=this.lightMap.toJSON(e).uuid,n.lightMapIntensity=this.lightMapIntensity),this.aoMap&&this.aoMap.isTexture&&(n.aoMap=this.aoMap.toJSON(e).uuid,n.aoMapIntensity=this.aoMapIntensity),this.bumpMap&&this.bumpMap.isTexture&&(n.bumpMap=this.bumpMap.toJSON(e).uuid,n.bumpScale=this.bumpScale),this.normalMap&&this.normalMap.isTexture&&(n.normalMap=this.normalMap.toJSON(e).uuid,n.normalMapType=this.normalMapType,n.normalScale=this.normalScale.toArray()),this.displacementMap&&this.displacementMap.isTexture&&(n.displacementMap=this.displacementMap.toJSON(e).uuid,n.displacementScale=this.displacementScale,n.displacementBias=this.displacementBias),this.roughnessMap&&this.roughnessMap.isTexture&&(n.roughnessMap=this.roughnessMap.toJSON(e).uuid),this.metalnessMap&&this.metalnessMap.isTexture&&(n.metalnessMap=this.metalnessMap.toJSON(e).uuid),this.emissiveMap&&this.emissiveMap.isTexture&&(n.emissiveMap=this.emissiveMap.toJSON(e).uuid),this.specularMap&&this.specularMap.isTexture&&(n.specularMap=this.specularMap.toJSON(e).uuid),this.specularIntensityMap&&this.specularIntensityMap.isTexture&&(n.specularIntensityMap=this.specularIntensityMap.toJSON(e).uuid),this.specularColorMap&&this.specularColorMap.isTexture&&(n.specularColorMap=this.specularColorMap.toJSON(e).uuid),this.envMap&&this.envMap.isTexture&&(n.envMap=this.envMap.toJSON(e).uuid,this.combine!==void 0&&(n.combine=this.combine)),this.envMapRotation!==void 0&&(n.envMapRotation=this.envMapRotation.toArray()),this.envMapIntensity!==void 0&&(n.envMapIntensity=this.envMapIntensity),this.reflectivity!==void 0&&(n.reflectivity=this.reflectivity),this.refractionRatio!==void 0&&(n.refractionRatio=this.refractionRatio),this.gradientMap&&this.gradientMap.isTexture&&(n.gradientMap=this.gradientMap.toJSON(e).uuid),this.transmission!==void 0&&(n.transmission=this.transmission),this.transmissionMap&&this.transmissionMap.isTexture&&(n.transmissionMap=this.transmissionMap.toJSON(e).uuid),this.thickness!==void 0&&(n.thickness=this.thickness),this.thicknessMap&&this.thicknessMap.isTexture&&(n.thicknessMap=this.thicknessMap.toJSON(e).uuid),this.attenuationDistance!==void 0&&(n.attenuationDistance=this.attenuationDistance),this.attenuationColor!==void 0&&(n.attenuationColor=this.attenuationColor.getHex()),this.size!==void 0&&(n.size=this.size),this.sizeAttenuation!==void 0&&(n.sizeAttenuation=this.sizeAttenuation),Array.isArray(this.clippingPlanes)&&this.clippingPlanes.length>0&&(n.clippingPlanes=this.clippingPlanes.map(s=>s.toJSON())),this.rotation!==void 0&&(n.rotation=this.rotation),this.depthPacking!==void 0&&(n.depthPacking=this.depthPacking),this.linewidth!==void 0&&(n.linewidth=this.linewidth),this.linecap!==void 0&&(n.linecap=this.linecap),this.linejoin!==void 0&&(n.linejoin=this.linejoin),this.dashSize!==void 0&&(n.dashSize=this.dashSize),this.gapSize!==void 0&&(n.gapSize=this.gapSize),this.scale!==void 0&&(n.scale=this.scale),this.wireframe!==void 0&&(n.wireframe=this.wireframe),this.wireframeLinewidth!==void 0&&(n.wireframeLinewidth=this.wireframeLinewidth),this.wireframeLinecap!==void 0&&(n.wireframeLinecap=this.wireframeLinecap),this.wireframeLinejoin!==void 0&&(n.wireframeLinejoin=this.wireframeLinejoin),this.flatShading!==void 0&&(n.flatShading=this.flatShading),this.fog!==void 0&&(n.fog=this.fog),Object.keys(this.userData).length>0&&(n.userData=this.userData);function r(s){const o=[];for(const a in s){const c=s[a];delete c.metadata,o.push(c)}return o}if(t){const s=r(e.textures),o=r(e.images);s.length>0&&(n.textures=s),o.length>0&&(n.images=o)}return n}fromJSON(e,t){if(e.uuid!==void 0&&(this.uuid=e.uuid),e.name!==void 0&&(this.name=e.name),e.color!==void 0&&this.color!==void 0&&this.color.setHex(e.color),e.roughness!==void 0&&(this.roughness=e.roughness),e.metalness!==void 0&&(this.metalness=e.metalness),e.sheen!==void 0&&(this.sheen=e.sheen),e.sheenColor!==void 0&&(this.sheenColor=new ht().setHex(e.sheenColor)),e.sheenRoughness!==void 0&&(this.sheenRoughness=e.sheenRoughness),e.emissive!==void 0&&this.emissive!==void 0&&this.emissive.setHex(e.emissive),e.specular!==void 0&&this.specular!==void 0&&this.specular.setHex(e.specular),e.specularIntensity!==void 0&&(this.specularIntensity=e.specularIntensity),e.specularColor!==void 0&&this.specularColor!==void 0&&this.specularColor.setHex(e.specularColor),e.shininess!==void 0&&(this.shininess=e.shininess),e.clearcoat!==void 0&&(this.clearcoat=e.clearcoat),e.clearcoatRoughness!==void 0&&(this.clearcoatRoughness=e.clearcoatRoughness),e.diffuseRoughness!==void 0&&(this.diffuseRoughness=e.diffuseRoughness),e.dispersion!==void 0&&(this.dispersion=e.dispersion),e.retroreflectivity!==void 0&&(this.retroreflectivity=e.retroreflectivity),e.iridescence!==void 0&&(this.iridescence=e.iridescence),e.iridescenceIOR!==void 0&&(this.iridescenceIOR=e.iridescenceIOR),e.iridescenceThicknessMinimum!==void 0&&(this.iridescenceThicknessMinimum=e.iridescenceThicknessMinimum),e.iridescenceThicknessMaximum!==void 0&&(this.iridescenceThicknessMaximum=e.iridescenceThicknessMaximum),e.iridescenceThicknessRange!==void 0&&(this.iridescenceThicknessMinimum=e.iridescenceThicknessRange[0],this.iridescenceThicknessMaximum=e.iridescenceThicknessRange[1]),e.transmission!==void 0&&(this.transmission=e.transmission),e.thickness!==void 0&&(this.thickness=e.thickness),e.attenuationDistance!==void 0&&(this.attenuationDistance=e.attenuationDistance),e.attenuationColor!==void 0&&this.attenuationColor!==void 0&&this.attenuationColor.setHex(e.attenuationColor),e.anisotropy!==void 0&&(this.anisotropy=e.anisotropy),e.anisotropyRotation!==void 0&&(this.anisotropyRotation=e.anisotropyRotation),e.fog!==void 0&&(this.fog=e.fog),e.flatShading!==void 0&&(this.flatShading=e.flatShading),e.blending!==void 0&&(this.blending=e.blending),e.combine!==void 0&&(this.combine=e.combine),e.side!==void 0&&(this.side=e.side),e.shadowSide!==void 0&&(this.shadowSide=e.shadowSide),e.opacity!==void 0&&(this.opacity=e.opacity),e.transparent!==void 0&&(this.transparent=e.transparent),e.alphaTest!==void 0&&(this.alphaTest=e.alphaTest),e.alphaHash!==void 0&&(this.alphaHash=e.alphaHash),e.depthFunc!==void 0&&(this.depthFunc=e.depthFunc),e.depthTest!==void 0&&(this.depthTest=e.depthTest),e.depthWrite!==void 0&&(this.depthWrite=e.depthWrite),e.colorWrite!==void 0&&(this.colorWrite=e.colorWrite),e.clippingPlanes!==void 0&&(this.clippingPlanes=e.clippingPlanes.map(n=>new yr().fromJSON(n))),e.clipIntersection!==void 0&&(this.clipIntersection=e.clipIntersection),e.clipShadows!==void 0&&(this.clipShadows=e.clipShadows),e.depthPacking!==void 0&&(this.depthPacking=e.depthPacking),e.blendSrc!==void 0&&(this.blendSrc=e.blendSrc),e.blendDst!==void 0&&(this.blendDst=e.blendDst),e.blendEquation!==void 0&&(this.blendEquation=e.blendEquation),e.blendSrcAlpha!==void 0&&(this.blendSrcAlpha=e.blendSrcAlpha),e.blendDstAlpha!==void 0&&(this.blendDstAlpha=e.blendDstAlpha),e.blendEquationAlpha!==void 0&&(this.blendEquationAlpha=e.blendEquationAlpha),e.blendColor!==void 0&&this.blendColor!==void 0&&this.blendColor.setHex(e.blendColor),e.blendAlpha!==void 0&&(this.blendAlpha=e.blendAlpha),e.stencilWriteMask!==void 0&&(this.stencilWriteMask=e.stencilWriteMask),e.stencilFunc!==void 0&&(this.stencilFunc=e.stencilFunc),e.stencilRef!==void 0&&(this.stencilRef=e.stencilRef),e.stencilFuncMask!==void 0&&(this.stencilFuncMask=e.stencilFuncMask),e.stencilFail!==void 0&&(this.stencilFail=e.stencilFail),e.stencilZFail!==void 0&&(this.stencilZFail=e.stencilZFail),e.stencilZPass!==void 0&&(this.stencilZPass=e.stencilZPass),e.stencilWrite!==void 0&&(this.stencilWrite=e.stencilWrite),e.wireframe!==void 0&&(this.wireframe=e.wireframe),e.wireframeLinewidth!==void 0&&(this.wireframeLinewidth=e.wireframeLinewidth),e.wireframeLinecap!==void 0&&(this.wireframeLinecap=e.wireframeLinecap),e.wireframeLinejoin!==void 0&&(this.wireframeLinejoin=e.wireframeLinejoin),e.rotation!==void 0&&(this.rotation=e.rotation),e.linewidth!==void 0&&(this.linewidth=e.linewidth),e.linecap!==void 0&&(this.linecap=e.linecap),e.linejoin!==void 0&&(this.linejoin=e.linejoin),e.dashSize!==void 0&&(this.dashSize=e.dashSize),e.gapSize!==void 0&&(this.gapSize=e.gapSize),e.scale!==void 0&&(this.scale=e.scale),e.polygonOffset!==void 0&&(this.polygonOffset=e.polygonOffset),e.polygonOffsetFactor!==void 0&&(this.polygonOffsetFactor=e.polygonOffsetFactor),e.polygonOffsetUnits!==void 0&&(this.polygonOffsetUnits=e.polygonOffsetUnits),e.dithering!==void 0&&(this.dithering=e.dithering),e.alphaToCoverage!==void 0&&(this.alphaToCoverage=e.alphaToCoverage),e.premultipliedAlpha!==void 0&&(this.premultipliedAlpha=e.premultipliedAlpha),e.forceSinglePass!==void 0&&(this.forceSinglePass=e.forceSinglePass),e.allowOverride!==void 0&&(this.allowOverride=e.allowOverride),e.visible!==void 0&&(this.visible=e.visible),e.toneMapped!==void 0&&(this.toneMapped=e.toneMapped),e.userData!==void 0&&(this.userData=e.userData),e.vertexColors!==void 0&&(typeof e.vertexColors=="number"?this.vertexColors=e.vertexColors>0:this.vertexColors=e.vertexColors),e.size!==void 0&&(this.size=e.size),e.sizeAttenuation!==void 0&&(this.sizeAttenuation=e.sizeAttenuation),e.map!==void 0&&(this.map=t[e.map]||null),e.matcap!==void 0&&(this.matcap=t[e.matcap]||null),e.alphaMap!==void 0&&(this.alphaMap=t[e.alphaMap]||null),e.bumpMap!==void 0&&(this.bumpMap=t[e.bumpMap]||null),e.bumpScale!==void 0&&(this.bumpScale=e.bumpScale),e.normalMap!==void 0&&(this.normalMap=t[e.normalMap]||null),e.normalMapType!==void 0&&(this.normalMapType=e.normalMapType),e.normalScale!==void 0){let n=e.normalScale;Array.isArray(n)===!1&&(n=[n,n]),this.normalScale=new nt().fromArray(n)}return e.displacementMap!==void 0&&(this.displacementMap=t[e.displacementMap]||null),e.displacementScale!==void 0&&(this.displacementScale=e.displacementScale),e.displacementBias!==void 0&&(this.displacementBias=e.displacementBias),e.roughnessMap!==void 0&&(this.roughnessMap=t[e.roughnessMap]||null),e.metalnessMap!==void 0&&(this.metalnessMap=t[e.metalnessMap]||null),e.emissiveMap!==void 0&&(this.emissiveMap=t[e.emissiveMap]||null),e.emissiveIntensity!==void 0&&(this.emissiveIntensity=e.emissiveIntensity),e.specularMap!==void 0&&(this.specularMap=t[e.specularMap]||null),e.specularIntensityMap!==void 0&&(this.specularIntensityMap=t[e.specularIntensityMap]||null),e.specularColorMap!==void 0&&(this.specularColorMap=t[e.specularColorMap]||null),e.envMap!==void 0&&(this.envMap=t[e.envMap]||null),e.envMapRotation!==void 0&&this.envMapRotation.fromArray(e.envMapRotation),e.envMapIntensity!==void 0&&(this.envMapIntensity=e.envMapIntensity),e.reflectivity!==void 0&&(this.reflectivity=e.reflectivity),e.refractionRatio!==void 0&&(this.refractionRatio=e.refractionRatio),e.lightMap!==void 0&&(this.lightMap=t[e.lightMap]||null),e.lightMapIntensity!==void 0&&(this.lightMapIntensity=e.lightMapIntensity),e.aoMap!==void 0&&(this.aoMap=t[e.aoMap]||null),e.aoMapIntensity!==void 0&&(this.aoMapIntensity=e.aoMapIntensity),e.gradientMap!==void 0&&(this.gradientMap=t[e.gradientMap]||null),e.clearcoatMap!==void 0&&(this.clearcoatMap=t[e.clearcoatMap]||null),e.clearcoatRoughnessMap!==void 0&&(this.clearcoatRoughnessMap=t[e.clearcoatRoughnessMap]||null),e.clearcoatNormalMap!==void 0&&(this.clearcoatNormalMap=t[e.clearcoatNormalMap]||null),e.clearcoatNormalScale!==void 0&&(this.clearcoatNormalScale=new nt().fromArray(e.clearcoatNormalScale)),e.diffuseRoughnessMap!==void 0&&(this.diffuseRoughnessMap=t[e.diffuseRoughnessMap]||null),e.iridescenceMap!==void 0&&(this.iridescenceMap=t[e.iridescenceMap]||null),e.iridescenceThicknessMap!==void 0&&(this.iridescenceThicknessMap=t[e.iridescenceThicknessMap]||null),e.transmissionMap!==void 0&&(this.transmissionMap=t[e.transmissionMap]||null),e.thicknessMap!==void 0&&(this.thicknessMap=t[e.thicknessMap]||null),e.anisotropyMap!==void 0&&(this.anisotropyMap=t[e.anisotropyMap]||null),e.sheenColorMap!==void 0&&(this.sheenColorMap=t[e.sheenColorMap]||null),e.sheenRoughnessMap!==void 0&&(this.sheenRoughnessMap=t[e.sheenRoughnessMap]||null),this}clone(){return new this.constructor().copy(this)}copy(e){this.name=e.name,this.blending=e.blending,this.side=e.side,this.vertexColors=e.vertexColors,this.opacity=e.opacity,this.transparent=e.transparent,this.blendSrc=e.blendSrc,this.blendDst=e.blendDst,this.blendEquation=e.blendEquation,this.blendSrcAlpha=e.blendSrcAlpha,this.blendDstAlpha=e.blendDstAlpha,this.blendEquationAlpha=e.blendEquationAlpha,this.blendColor.copy(e.blendColor),this.blendAlpha=e.blendAlpha,this.depthFunc=e.depthFunc,this.depthTest=e.depthTest,this.depthWrite=e.depthWrite,this.stencilWriteMask=e.stencilWriteMask,this.stencilFunc=e.stencilFunc,this.stencilRef=e.stencilRef,this.stencilFuncMask=e.stencilFuncMask,this.stencilFail=e.stencilFail,this.stencilZFail=e.stencilZFail,this.stencilZPass=e.stencilZPass,this.stencilWrite=e.stencilWrite;const t=e.clippingPlanes;let n=null;if(t!==null){const r=t.length;n=new Array(r);for(let s=0;s!==r;++s)n[s]=t[s].clone()}return this.clippingPlanes=n,this.clipIntersection=e.clipIntersection,this.clipShadows=e.clipShadows,this.shadowSide=e.shadowSide,this.colorWrite=e.colorWrite,this.precision=e.precision,this.polygonOffset=e.polygonOffset,this.polygonOffsetFactor=e.polygonOffsetFactor,this.polygonOffsetUnits=e.polygonOffsetUnits,this.dithering=e.dithering,this.alphaTest=e.alphaTest,this.alphaHash=e.alphaHash,this.alphaToCoverage=e.alphaToCoverage,this.premultipliedAlpha=e.premultipliedAlpha,this.forceSinglePass=e.forceSinglePass,this.allowOverride=e.allowOverride,this.visible=e.visible,this.toneMapped=e.toneMapped,this.userData=JSON.parse(JSON.stringify(e.userData)),this}dispose(){this.dispatchEvent({type:"dispose"})}set needsUpdate(e){e===!0&&this.version++}}const xr=new X,Fu=new X,qa=new X,Ya=new X;class Sa{constructor(e=new X,t=new X(0,0,-1)){this.origin=e,this.direction=t}set(e,t){return this.origin.copy(e),this.direction.copy(t),this}copy(e){return this.origin.copy(e.origin),this.direction.copy(e.direction),this}at(e,t){return t.copy(this.origin).addScaledVector(this.direction,e)}lookAt(e){return this.direction.copy(e).sub(this.origin).normalize(),this}recast(e){return this.origin.copy(this.at(e,xr)),this}closestPointToPoint(e,t){t.subVectors(e,this.origin);const n=t.dot(this.direction);return n<0?t.copy(this.origin):t.copy(this.origin).addScaledVector(this.direction,n)}distanceToPoint(e){return Math.sqrt(this.distanceSqToPoint(e))}distanceSqToPoint(e){const t=xr.subVectors(e,this.origin).dot(this.direction);return t<0?this.origin.distanceToSquared(e):(xr.copy(this.origin).addScaledVector(this.direction,t),xr.distanceToSquared(e))}distanceSqToSegment(e,t,n,r){Fu.copy(e).add(t).multiplyScalar(.5),qa.copy(t).sub(e).normalize(),Ya.copy(this.origin).sub(Fu);const s=e.distanceTo(t)*.5,o=-this.direction.dot(qa),a=Ya.dot(this.direction),c=-Ya.dot(qa),l=Ya.lengthSq(),h=Math.abs(1-o*o);let d,f,p,_;if(h>0)if(d=o*c-a,f=o*a-c,_=s*h,d>=0)if(f>=-_)if(f<=_){const b=1/h;d*=b,f*=b,p=d*(d+o*f+2*a)+f*(o*d+f+2*c)+l}else f=s,d=Math.max(0,-(o*f+a)),p=-d*d+f*(f+2*c)+l;else f=-s,d=Math.max(0,-(o*f+a)),p=-d*d+f*(f+2*c)+l;else f<=-_?(d=Math.max(0,-(-o*s+a)),f=d>0?-s:Math.min(Math.max(-s,-c),s),p=-d*d+f*(f+2*c)+l):f<=_?(d=0,f=Math.min(Math.max(-s,-c),s),p=f*(f+2*c)+l):(d=Math.max(0,-(o*s+a)),f=d>0?s:Math.min(Math.max(-s,-c),s),p=-d*d+f*(f+2*c)+l);else f=o>0?-s:s,d=Math.max(0,-(o*f+a)),p=-d*d+f*(f+2*c)+l;return n&&n.copy(this.origin).addScaledVector(this.direction,d),r&&r.copy(Fu).addScaledVector(qa,f),p}intersectSphere(e,t){if(e.radius<0)return null;xr.subVectors(e.center,this.origin);const n=xr.dot(this.direction),r=xr.dot(xr)-n*n,s=e.radius*e.radius;if(r>s)return null;const o=Math.sqrt(s-r),a=n-o,c=n+o;return c<0?null:a<0?this.at(c,t):this.at(a,t)}intersectsSphere(e){return e.radius<0?!1:this.distanceSqToPoint(e.center)<=e.radius*e.radius}distanceToPlane(e){const t=e.normal.dot(this.direction);if(t===0)return e.distanceToPoint(this.origin)===0?0:null;const n=-(this.origin.dot(e.normal)+e.constant)/t;return n>=0?n:null}intersectPlane(e,t){const n=this.distanceToPlane(e);return n===null?null:this.at(n,t)}intersectsPlane(e){const t=e.distanceToPoint(this.origin);return t===0||e.normal.dot(this.direction)*t<0}intersectBox(e,t){let n,r,s,o,a,c;const l=1/this.direction.x,h=1/this.direction.y,d=1/this.direction.z,f=this.origin;return l>=0?(n=(e.min.x-f.x)*l,r=(e.max.x-f.x)*l):(n=(e.max.x-f.x)*l,r=(e.min.x-f.x)*l),h>=0?(s=(e.min.y-f.y)*h,o=(e.max.y-f.y)*h):(s=(e.max.y-f.y)*h,o=(e.min.y-f.y)*h),n>o||s>r||((s>n||isNaN(n))&&(n=s),(o<r||isNaN(r))&&(r=o),d>=0?(a=(e.min.z-f.z)*d,c=(e.max.z-f.z)*d):(a=(e.max.z-f.z)*d,c=(e.min.z-f.z)*d),n>c||a>r)||((a>n||n!==n)&&(n=a),(c<r||r!==r)&&(r=c),r<0)?null:this.at(n>=0?n:r,t)}intersectsBox(e){return this.intersectBox(e,xr)!==null}intersectTriangle(e,t,n,r,s){const o=this.origin,a=this.direction,c=a.x,l=a.y,h=a.z,d=e.x-o.x,f=e.y-o.y,p=e.z-o.z,_=t.x-o.x,b=t.y-o.y,g=t.z-o.z,v=n.x-o.x,S=n.y-o.y,M=n.z-o.z,E=Math.abs(c),C=Math.abs(l),A=Math.abs(h);let m,T,O,D,F,V,J,k,q,re,$,se;if(E>=C&&E>=A?(O=c,V=d,q=_,se=v,c>=0?(m=l,T=h,D=f,F=p,J=b,k=g,re=S,$=M):(m=h,T=l,D=p,F=f,J=g,k=b,re=M,$=S)):C>=A?(O=l,V=f,q=b,se=S,l>=0?(m=h,T=c,D=p,F=d,J=g,k=_,re=M,$=v):(m=c,T=h,D=d,F=p,J=_,k=g,re=v,$=M)):(O=h,V=p,q=g,se=M,h>=0?(m=c,T=l,D=d,F=f,J=_,k=b,re=v,$=S):(m=l,T=c,D=f,F=d,J=b,k=_,re=S,$=v)),O===0)return null;const ne=m/O,Z=T/O,ie=1/O,de=D-ne*V,he=F-Z*V,ae=J-ne*q,_e=k-Z*q,xe=re-ne*se,me=$-Z*se,Me=xe*_e-me*ae,ke=de*me-he*xe,et=ae*he-_e*de;if(r){if(Me<0||ke<0||et<0)return null}else if((Me<0||ke<0||et<0)&&(Me>0||ke>0||et>0))return null;const Fe=Me+ke+et;if(Fe===0)return null;const rt=ie*(Me*V+ke*q+et*se);return(Fe>0?rt<0:rt>0)?null:this.at(rt/Fe,s)}applyMatrix4(e){return this.origin.applyMatrix4(e),this.direction.transformDirection(e),this}equals(e){return e.origin.equals(this.origin)&&e.direction.equals(this.direction)}clone(){return new this.constructor().copy(this)}}class qf extends Es{constructor(e){super(),this.isMeshBasicMaterial=!0,this.type="MeshBasicMaterial",this.color=new ht(16777215),this.map=null,this.lightMap=null,this.lightMapIntensity=1,this.aoMap=null,this.aoMapIntensity=1,this.specularMap=null,this.alphaMap=null,this.envMap=null,this.envMapRotation=new Ar,this.combine=If,this.reflectivity=1,this.refractionRatio=.98,this.wireframe=!1,this.wireframeLinewidth=1,this.wireframeLinecap="round",this.wireframeLinejoin="round",this.fog=!0,this.setValues(e)}copy(e){return super.copy(e),this.color.copy(e.color),this.map=e.map,this.lightMap=e.lightMap,this.lightMapIntensity=e.lightMapIntensity,this.aoMap=e.aoMap,this.aoMapIntensity=e.aoMapIntensity,this.specularMap=e.specularMap,this.alphaMap=e.alphaMap,this.envMap=e.envMap,this.envMapRotation.copy(e.envMapRotation),this.combine=e.combine,this.reflectivity=e.reflectivity,this.refractionRatio=e.refractionRatio,this.wireframe=e.wireframe,this.wireframeLinewidth=e.wireframeLinewidth,this.wireframeLinecap=e.wireframeLinecap,this.wireframeLinejoin=e.wireframeLinejoin,this.fog=e.fog,this}}const um=new yt,as=new Sa,$a=new Rr,hm=new X,Ka=new X,Za=new X,ja=new X,Ou=new X,Ja=new X,fm=new X,Qa=new X;class ze extends fn{constructor(e=new hn,t=new qf){super(),this.isMesh=!0,this.type="Mesh",this.geometry=e,this.material=t,this.morphTargetDictionary=void 0,this.morphTargetInfluences=void 0,this.count=1,this.updateMorphTargets()}copy(e,t){return super.copy(e,t),e.morphTargetInfluences!==void 0?this.morphTargetInfluences=e.morphTargetInfluences.slice():this.morphTargetInfluences=void 0,e.morphTargetDictionary!==void 0?this.morphTargetDictionary=Object.assign({},e.morphTargetDictionary):this.morphTargetDictionary=void 0,this.material=Array.isArray(e.material)?e.material.slice():e.material,this.geometry=e.geometry,this}updateMorphTargets(){const t=this.geometry.morphAttributes,n=Object.keys(t);if(n.length>0){const r=t[n[0]];if(r!==void 0){this.morphTargetInfluences=[],this.morphTargetDictionary={};for(let s=0,o=r.length;s<o;s++){const a=r[s].name||String(s);this.morphTargetInfluences.push(0),this.morphTargetDictionary[a]=s}}}}getVertexPosition(e,t){const n=this.geometry,r=n.attributes.position,s=n.morphAttributes.position,o=n.morphTargetsRelative;t.fromBufferAttribute(r,e);const a=this.morphTargetInfluences;if(s&&a){Ja.set(0,0,0);for(let c=0,l=s.length;c<l;c++){const h=a[c],d=s[c];h!==0&&(Ou.fromBufferAttribute(d,e),o?Ja.addScaledVector(Ou,h):Ja.addScaledVector(Ou.sub(t),h))}t.add(Ja)}return t}intersectsFrustum(e){return e.intersectsObject(this)}raycast(e,t){const n=this.geometry,r=this.material,s=this.matrixWorld;r!==void 0&&(n.boundingSphere===null&&n.computeBoundingSphere(),$a.copy(n.boundingSphere),$a.applyMatrix4(s),as.copy(e.ray).recast(e.near),!($a.containsPoint(as.origin)===!1&&(as.intersectSphere($a,hm)===null||as.origin.distanceToSquared(hm)>(e.far-e.near)**2))&&(um.copy(s).invert(),as.copy(e.ray).applyMatrix4(um),!(n.boundingBox!==null&&as.intersectsBox(n.boundingBox)===!1)&&this._computeIntersections(e,t,as)))}_computeIntersections(e,t,n){let r;const s=this.geometry,o=this.material,a=s.index,c=s.attributes.position,l=s.attributes.uv,h=s.attributes.uv1,d=s.attributes.normal,f=s.groups,p=s.drawRange;if(a!==null)if(Array.isArray(o))for(let _=0,b=f.length;_<b;_++){const g=f[_],v=o[g.materialIndex],S=Math.max(g.start,p.start),M=Math.min(a.count,Math.min(g.start+g.count,p.start+p.count));for(let E=S,C=M;E<C;E+=3){const A=a.getX(E),m=a.getX(E+1),T=a.getX(E+2);r=el(this,v,e,n,l,h,d,A,m,T),r&&(r.faceIndex=Math.floor(E/3),r.face.materialIndex=g.materialIndex,t.push(r))}}else{const _=Math.max(0,p.start),b=Math.min(a.count,p.start+p.count);for(let g=_,v=b;g<v;g+=3){const S=a.getX(g),M=a.getX(g+1),E=a.getX(g+2);r=el(this,o,e,n,l,h,d,S,M,E),r&&(r.faceIndex=Math.floor(g/3),t.push(r))}}else if(c!==void 0)if(Array.isArray(o))for(let _=0,b=f.length;_<b;_++){const g=f[_],v=o[g.materialIndex],S=Math.max(g.start,p.start),M=Math.min(c.count,Math.min(g.start+g.count,p.start+p.count));for(let E=S,C=M;E<C;E+=3){const A=E,m=E+1,T=E+2;r=el(this,v,e,n,l,h,d,A,m,T),r&&(r.faceIndex=Math.floor(E/3),r.face.materialIndex=g.materialIndex,t.push(r))}}else{const _=Math.max(0,p.start),b=Math.min(c.count,p.start+p.count);for(let g=_,v=b;g<v;g+=3){const S=g,M=g+1,E=g+2;r=el(this,o,e,n,l,h,d,S,M,E),r&&(r.faceIndex=Math.floor(g/3),t.push(r))}}}}function oM(i,e,t,n,r,s,o,a){let c;if(e.side===ci?c=n.intersectTriangle(o,s,r,!0,a):c=n.intersectTriangle(r,s,o,e.side===Ss,a),c===null)return null;Qa.copy(a),Qa.applyMatrix4(i.matrixWorld);const l=t.ray.origin.distanceTo(Qa);return l<t.near||l>t.far?null:{distance:l,point:Qa.clone(),object:i}}function el(i,e,t,n,r,s,o,a,c,l){i.getVertexPosition(a,Ka),i.getVertexPosition(c,Za),i.getVertexPosition(l,ja);const h=oM(i,e,t,n,Ka,Za,ja,fm);if(h){const d=new X;Ai.getBarycoord(fm,Ka,Za,ja,d),r&&(h.uv=Ai.getInterpolatedAttribute(r,a,c,l,d,new nt)),s&&(h.uv1=Ai.getInterpolatedAttribute(s,a,c,l,d,new nt)),o&&(h.normal=Ai.getInterpolatedAttribute(o,a,c,l,d,new X),h.normal.dot(n.direction)>0&&h.normal.multiplyScalar(-1));const f={a,b:c,c:l,normal:new X,materialIndex:0};Ai.getNormal(Ka,Za,ja,f.normal),h.face=f,h.barycoord=d}return h}class d0 extends ni{constructor(e=null,t=1,n=1,r,s,o,a,c,l=Hn,h=Hn,d,f){super(null,o,a,c,l,h,r,s,d,f),this.isDataTexture=!0,this.image={data:e,width:t,height:n},this.generateMipmaps=!1,this.flipY=!1,this.unpackAlignment=1}}class dm extends Ci{constructor(e,t,n,r=1){super(e,t,n),this.isInstancedBufferAttribute=!0,this.meshPerAttribute=r}copy(e){return super.copy(e),this.meshPerAttribute=e.meshPerAttribute,this}toJSON(){const e=super.toJSON();return e.meshPerAttribute=this.meshPerAttribute,e.isInstancedBufferAttribute=!0,e}}const $s=new yt,pm=new yt,tl=[],mm=new cr,aM=new yt,Go=new ze,Vo=new Rr;class ku extends ze{constructor(e,t,n){super(e,t),this.isInstancedMesh=!0,this.instanceMatrix=new dm(new Float32Array(n*16),16),this.instanceColor=null,this.morphTexture=null,this.count=n,this.boundingBox=null,this.boundingSphere=null;for(let r=0;r<n;r++)this.setMatrixAt(r,aM)}computeBoundingBox(){const e=this.geometry,t=this.count;this.boundingBox===null&&(this.boundingBox=new cr),e.boundingBox===null&&e.computeBoundingBox(),this.boundingBox.makeEmpty();for(let n=0;n<t;n++)this.getMatrixAt(n,$s),mm.copy(e.boundingBox).applyMatrix4($s),this.boundingBox.union(mm)}computeBoundingSphere(){const e=this.geometry,t=this.count;this.boundingSphere===null&&(this.boundingSphere=new Rr),e.boundingSphere===null&&e.computeBoundingSphere(),this.boundingSphere.makeEmpty();for(let n=0;n<t;n++)this.getMatrixAt(n,$s),Vo.copy(e.boundingSphere).applyMatrix4($s),this.boundingSphere.union(Vo)}copy(e,t){return super.copy(e,t),this.instanceMatrix.copy(e.instanceMatrix),this.morphTexture=e.morphTexture!==null?e.morphTexture.clone():null,this.instanceColor=e.instanceColor!==null?e.instanceColor.clone():null,this.count=e.count,this.boundingBox=e.boundingBox!==null?e.boundingBox.clone():null,this.boundingSphere=e.boundingSphere!==null?e.boundingSphere.clone():null,this}getColorAt(e,t){return this.instanceColor===null?t.setRGB(1,1,1):t.fromArray(this.instanceColor.array,e*3)}getMatrixAt(e,t){return t.fromArray(this.instanceMatrix.array,e*16)}getMorphAt(e,t){const n=t.morphTargetInfluences,r=this.morphTexture.source.data.data,s=n.length+1,o=e*s+1;for(let a=0;a<n.length;a++)n[a]=r[o+a]}raycast(e,t){const n=this.matrixWorld,r=this.count;if(Go.geometry=this.geometry,Go.material=this.material,Go.material!==void 0&&(this.boundingSphere===null&&this.computeBoundingSphere(),Vo.copy(this.boundingSphere),Vo.applyMatrix4(n),e.ray.intersectsSphere(Vo)!==!1))for(let s=0;s<r;s++){this.getMatrixAt(s,$s),pm.multiplyMatrices(n,$s),Go.matrixWorld=pm,Go.raycast(e,tl);for(let o=0,a=tl.length;o<a;o++){const c=tl[o];c.instanceId=s,c.object=this,t.push(c)}tl.length=0}}setColorAt(e,t){return this.instanceColor===null&&(this.instanceColor=new dm(new Float32Array(this.instanceMatrix.count*3).fill(1),3)),t.toArray(this.instanceColor.array,e*3),this}setMatrixAt(e,t){return t.toArray(this.instanceMatrix.array,e*16),this}setMorphAt(e,t){const n=t.morphTargetInfluences,r=n.length+1;this.morphTexture===null&&(this.morphTexture=new d0(new Float32Array(r*this.count),r,this.count,Of,zi));const s=this.morphTexture.source.data.data;let o=0;for(let l=0;l<n.length;l++)o+=n[l];const a=this.geometry.morphTargetsRelative?1:1-o,c=r*e;return s[c]=a,s.set(n,c+1),this}updateMorphTargets(){}dispose(){super.dispose(),this.instanceMatrix.dispose(),this.instanceColor!==null&&this.instanceColor.dispose(),this.morphTexture!==null&&(this.morphTexture.dispose(),this.morphTexture=null)}}const ls=new Rr,lM=new nt(.5,.5),nl=new X;class va{constructor(e=new yr,t=new yr,n=new yr,r=new yr,s=new yr,o=new yr){this.planes=[e,t,n,r,s,o]}set(e,t,n,r,s,o){const a=this.planes;return a[0].copy(e),a[1].copy(t),a[2].copy(n),a[3].copy(r),a[4].copy(s),a[5].copy(o),this}copy(e){const t=this.planes;for(let n=0;n<6;n++)t[n].copy(e.planes[n]);return this}setFromProjectionMatrix(e,t=Hi,n=!1){const r=this.planes,s=e.elements,o=s[0],a=s[1],c=s[2],l=s[3],h=s[4],d=s[5],f=s[6],p=s[7],_=s[8],b=s[9],g=s[10],v=s[11],S=s[12],M=s[13],E=s[14],C=s[15];if(r[0].setComponents(l-o,p-h,v-_,C-S).normalize(),r[1].setComponents(l+o,p+h,v+_,C+S).normalize(),r[2].setComponents(l+a,p+d,v+b,C+M).normalize(),r[3].setComponents(l-a,p-d,v-b,C-M).normalize(),n)r[4].setComponents(c,f,g,E).normalize(),r[5].setComponents(l-c,p-f,v-g,C-E).normalize();else if(r[4].setComponents(l-c,p-f,v-g,C-E).normalize(),t===Hi)r[5].setComponents(l+c,p+f,v+g,C+E).normalize();else if(t===ga)r[5].setComponents(c,f,g,E).normalize();else throw new Error("THREE.Frustum.setFromProjectionMatrix(): Invalid coordinate system: "+t);return this}intersectsObject(e){if(e.boundingSphere!==void 0)e.boundingSphere===null&&e.computeBoundingSphere(),ls.copy(e.boundingSphere).applyMatrix4(e.matrixWorld);else{const t=e.geometry;t.boundingSphere===null&&t.computeBoundingSphere(),ls.copy(t.boundingSphere).applyMatrix4(e.matrixWorld)}return this.intersectsSphere(ls)}intersectsSprite(e){ls.center.set(0,0,0);const t=lM.distanceTo(e.center);return ls.radius=.7071067811865476+t,ls.applyMatrix4(e.matrixWorld),this.intersectsSphere(ls)}intersectsSphere(e){const t=this.planes,n=e.center,r=-e.radius;for(let s=0;s<6;s++)if(t[s].distanceToPoint(n)<r)return!1;return!0}intersectsBox(e){const t=this.planes;for(let n=0;n<6;n++){const r=t[n];if(nl.x=r.normal.x>0?e.max.x:e.min.x,nl.y=r.normal.y>0?e.max.y:e.min.y,nl.z=r.normal.z>0?e.max.z:e.min.z,r.distanceToPoint(nl)<0)return!1}return!0}containsPoint(e){const t=this.planes;for(let n=0;n<6;n++)if(t[n].distanceToPoint(e)<0)return!1;return!0}clone(){return new this.constructor().copy(this)}}const gm=new yt;class Yf{constructor(){this.coordinateSystem=Hi,this._frustums=[],this._count=0}setFromArrayCamera(e){const t=e.cameras,n=this._frustums;for(let r=0;r<t.length;r++){const s=t[r];gm.multiplyMatrices(s.projectionMatrix,s.matrixWorldInverse),n[r]===void 0&&(n[r]=new va),n[r].setFromProjectionMatrix(gm,s.coordinateSystem,s.reversedDepth)}return this._count=t.length,this}getFrustum(e){return this._frustums[e]}intersectsObject(e){const t=this._frustums;for(let n=0;n<this._count;n++)if(t[n].intersectsObject(e))return!0;return!1}intersectsSprite(e){const t=this._frustums;for(let n=0;n<this._count;n++)if(t[n].intersectsSprite(e))return!0;return!1}intersectsSphere(e){const t=this._frustums;for(let n=0;n<this._count;n++)if(t[n].intersectsSphere(e))return!0;return!1}intersectsBox(e){const t=this._frustums;for(let n=0;n<this._count;n++)if(t[n].intersectsBox(e))return!0;return!1}containsPoint(e){const t=this._frustums;for(let n=0;n<this._count;n++)if(t[n].containsPoint(e))return!0;return!1}copy(e){this.coordinateSystem=e.coordinateSystem;const t=this._frustums,n=e._frustums;for(let r=0;r<e._count;r++)t[r]===void 0&&(t[r]=new va),t[r].copy(n[r]);return this._count=e._count,this}clone(){return new Yf().copy(this)}}class so extends Es{constructor(e){super(),this.isLineBasicMaterial=!0,this.type="LineBasicMaterial",this.color=new ht(16777215),this.map=null,this.linewidth=1,this.linecap="round",this.linejoin="round",this.fog=!0,this.setValues(e)}copy(e){return super.copy(e),this.color.copy(e.color),this.map=e.map,this.linewidth=e.linewidth,this.linecap=e.linecap,this.linejoin=e.linejoin,this.fog=e.fog,this}}const ec=new X,tc=new X,_m=new yt,Wo=new Sa,il=new Rr,Bu=new X,vm=new X;class tr extends fn{constructor(e=new hn,t=new so){super(),this.isLine=!0,this.type="Line",this.geometry=e,this.material=t,this.morphTargetDictionary=void 0,this.morphTargetInfluences=void 0,this.updateMorphTargets()}copy(e,t){return super.copy(e,t),e.morphTargetInfluences!==void 0?this.morphTargetInfluences=e.morphTargetInfluences.slice():this.morphTargetInfluences=void 0,e.morphTargetDictionary!==void 0?this.morphTargetDictionary=Object.assign({},e.morphTargetDictionary):this.morphTargetDictionary=void 0,this.material=Array.isArray(e.material)?e.material.slice():e.material,this.geometry=e.geometry,this}computeLineDistances(){const e=this.geometry;if(e.index===null){const t=e.attributes.position,n=[0];for(let r=1,s=t.count;r<s;r++)ec.fromBufferAttribute(t,r-1),tc.fromBufferAttribute(t,r),n[r]=n[r-1],n[r]+=ec.distanceTo(tc);e.setAttribute("lineDistance",new Mt(n,1))}else Qe("Line.computeLineDistances(): Computation only possible with non-indexed BufferGeometry.");return this}intersectsFrustum(e){return e.intersectsObject(this)}raycast(e,t){const n=this.geometry,r=this.matrixWorld,s=e.params.Line.threshold,o=n.drawRange;if(n.boundingSphere===null&&n.computeBoundingSphere(),il.copy(n.boundingSphere),il.applyMatrix4(r),il.radius+=s,e.ray.intersectsSphere(il)===!1)return;_m.copy(r).invert(),Wo.copy(e.ray).applyMatrix4(_m);const a=s/((this.scale.x+this.scale.y+this.scale.z)/3),c=a*a,l=this.isLineSegments?2:1,h=n.index,f=n.attributes.position;if(h!==null){const p=Math.max(0,o.start),_=Math.min(h.count,o.start+o.count);for(let b=p,g=_-1;b<g;b+=l){const v=h.getX(b),S=h.getX(b+1),M=rl(this,e,Wo,c,v,S,b);M&&t.push(M)}if(this.isLineLoop){const b=h.getX(_-1),g=h.getX(p),v=rl(this,e,Wo,c,b,g,_-1);v&&t.push(v)}}else{const p=Math.max(0,o.start),_=Math.min(f.count,o.start+o.count);for(let b=p,g=_-1;b<g;b+=l){const v=rl(this,e,Wo,c,b,b+1,b);v&&t.push(v)}if(this.isLineLoop){const b=rl(this,e,Wo,c,_-1,p,_-1);b&&t.push(b)}}}updateMorphTargets(){const t=this.geometry.morphAttributes,n=Object.keys(t);if(n.length>0){const r=t[n[0]];if(r!==void 0){this.morphTargetInfluences=[],this.morphTargetDictionary={};for(let s=0,o=r.length;s<o;s++){const a=r[s].name||String(s);this.morphTargetInfluences.push(0),this.morphTargetDictionary[a]=s}}}}}function rl(i,e,t,n,r,s,o){const a=i.geometry.attributes.position;if(ec.fromBufferAttribute(a,r),tc.fromBufferAttribute(a,s),t.distanceSqToSegment(ec,tc,Bu,vm)>n)return;Bu.applyMatrix4(i.matrixWorld);const l=e.ray.origin.distanceTo(Bu);if(!(l<e.near||l>e.far))return{distance:l,point:vm.clone().applyMatrix4(i.matrixWorld),index:o,face:null,faceIndex:null,barycoord:null,object:i}}const xm=new X,ym=new X;class zu extends tr{constructor(e,t){super(e,t),this.isLineSegments=!0,this.type="LineSegments"}computeLineDistances(){const e=this.geometry;if(e.index===null){const t=e.attributes.position,n=[];for(let r=0,s=t.count;r<s;r+=2)xm.fromBufferAttribute(t,r),ym.fromBufferAttribute(t,r+1),n[r]=r===0?0:n[r-1],n[r+1]=n[r]+xm.distanceTo(ym);e.setAttribute("lineDistance",new Mt(n,1))}else Qe("LineSegments.computeLineDistances(): Computation only possible with non-indexed BufferGeometry.");return this}}class p0 extends Es{constructor(e){super(),this.isPointsMaterial=!0,this.type="PointsMaterial",this.color=new ht(16777215),this.map=null,this.alphaMap=null,this.size=1,this.sizeAttenuation=!0,this.fog=!0,this.setValues(e)}copy(e){return super.copy(e),this.color.copy(e.color),this.map=e.map,this.alphaMap=e.alphaMap,this.size=e.size,this.sizeAttenuation=e.sizeAttenuation,this.fog=e.fog,this}}const Sm=new yt,af=new Sa,sl=new Rr,ol=new X;class cM extends fn{constructor(e=new hn,t=new p0){super(),this.isPoints=!0,this.type="Points",this.geometry=e,this.material=t,this.morphTargetDictionary=void 0,this.morphTargetInfluences=void 0,this.updateMorphTargets()}copy(e,t){return super.copy(e,t),e.morphTargetInfluences!==void 0?this.morphTargetInfluences=e.morphTargetInfluences.slice():this.morphTargetInfluences=void 0,e.morphTargetDictionary!==void 0?this.morphTargetDictionary=Object.assign({},e.morphTargetDictionary):this.morphTargetDictionary=void 0,this.material=Array.isArray(e.material)?e.material.slice():e.material,this.geometry=e.geometry,this}intersectsFrustum(e){return e.intersectsObject(this)}raycast(e,t){const n=this.geometry,r=this.matrixWorld,s=e.params.Points.threshold,o=n.drawRange;if(n.boundingSphere===null&&n.computeBoundingSphere(),sl.copy(n.boundingSphere),sl.applyMatrix4(r),sl.radius+=s,e.ray.intersectsSphere(sl)===!1)return;Sm.copy(r).invert(),af.copy(e.ray).applyMatrix4(Sm);const a=s/((this.scale.x+this.scale.y+this.scale.z)/3),c=a*a,l=n.index,d=n.attributes.position;if(l!==null){const f=Math.max(0,o.start),p=Math.min(l.count,o.start+o.count);for(let _=f,b=p;_<b;_++){const g=l.getX(_);ol.fromBufferAttribute(d,g),Mm(ol,g,c,r,e,t,this)}}else{const f=Math.max(0,o.start),p=Math.min(d.count,o.start+o.count);for(let _=f,b=p;_<b;_++)ol.fromBufferAttribute(d,_),Mm(ol,_,c,r,e,t,this)}}updateMorphTargets(){const t=this.geometry.morphAttributes,n=Object.keys(t);if(n.length>0){const r=t[n[0]];if(r!==void 0){this.morphTargetInfluences=[],this.morphTargetDictionary={};for(let s=0,o=r.length;s<o;s++){const a=r[s].name||String(s);this.morphTargetInfluences.push(0),this.morphTargetDictionary[a]=s}}}}}function Mm(i,e,t,n,r,s,o){const a=af.distanceSqToPoint(i);if(a<t){const c=new X;af.closestPointToPoint(i,c),c.applyMatrix4(n);const l=r.ray.origin.distanceTo(c);if(l<r.near||l>r.far)return;s.push({distance:l,distanceToRay:Math.sqrt(a),point:c,index:e,face:null,faceIndex:null,barycoord:null,object:o})}}class m0 extends ni{constructor(e=[],t=vo,n,r,s,o,a,c,l,h){super(e,t,n,r,s,o,a,c,l,h),this.isCubeTexture=!0,this.flipY=!1}get images(){return this.image}set images(e){this.image=e}}class yo extends ni{constructor(e,t,n=ar,r,s,o,a=Hn,c=Hn,l,h=Jr,d=1){if(h!==Jr&&h!==$r)throw new Error("THREE.DepthTexture: format must be either THREE.DepthFormat or THREE.DepthStencilFormat");const f={width:e,height:t,depth:d};super(f,r,s,o,a,c,h,n,l),this.isDepthTexture=!0,this.flipY=!1,this.generateMipmaps=!1,this.compareFunction=null}copy(e){return super.copy(e),this.source=new Wf(Object.assign({},e.image)),this.compareFunction=e.compareFunction,this}toJSON(e){const t=super.toJSON(e);return t.compareFunction=this.compareFunction,t}}class g0 extends yo{constructor(e,t=ar,n=vo,r,s,o=Hn,a=Hn,c,l=Jr){const h={width:e,height:e,depth:1},d=[h,h,h,h,h,h];super(e,e,t,n,r,s,o,a,c,l),this.image=d,this.isCubeDepthTexture=!0,this.isCubeTexture=!0}get images(){return this.image}set images(e){this.image=e}}class _0 extends ni{constructor(e=null){super(),this.sourceTexture=e,this.isExternalTexture=!0}copy(e){return super.copy(e),this.sourceTexture=e.sourceTexture,this}}class nn extends hn{constructor(e=1,t=1,n=1,r=1,s=1,o=1){super(),this.type="BoxGeometry",this.parameters={width:e,height:t,depth:n,widthSegments:r,heightSegments:s,depthSegments:o};const a=this;r=Math.floor(r),s=Math.floor(s),o=Math.floor(o);const c=[],l=[],h=[],d=[];let f=0,p=0;_("z","y","x",-1,-1,n,t,e,o,s,0),_("z","y","x",1,-1,n,t,-e,o,s,1),_("x","z","y",1,1,e,n,t,r,o,2),_("x","z","y",1,-1,e,n,-t,r,o,3),_("x","y","z",1,-1,e,t,n,r,s,4),_("x","y","z",-1,-1,e,t,-n,r,s,5),this.setIndex(c),this.setAttribute("position",new Mt(l,3)),this.setAttribute("normal",new Mt(h,3)),this.setAttribute("uv",new Mt(d,2));function _(b,g,v,S,M,E,C,A,m,T,O){const D=E/m,F=C/T,V=E/2,J=C/2,k=A/2,q=m+1,re=T+1;let $=0,se=0;const ne=new X;for(let Z=0;Z<re;Z++){const ie=Z*F-J;for(let de=0;de<q;de++){const he=de*D-V;ne[b]=he*S,ne[g]=ie*M,ne[v]=k,l.push(ne.x,ne.y,ne.z),ne[b]=0,ne[g]=0,ne[v]=A>0?1:-1,h.push(ne.x,ne.y,ne.z),d.push(de/m),d.push(1-Z/T),$+=1}}for(let Z=0;Z<T;Z++)for(let ie=0;ie<m;ie++){const de=f+ie+q*Z,he=f+ie+q*(Z+1),ae=f+(ie+1)+q*(Z+1),_e=f+(ie+1)+q*Z;c.push(de,he,_e),c.push(he,ae,_e),se+=6}a.addGroup(p,se,O),p+=se,f+=$}}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}static fromJSON(e){return new nn(e.width,e.height,e.depth,e.widthSegments,e.heightSegments,e.depthSegments)}}class qn extends hn{constructor(e=1,t=1,n=1,r=32,s=1,o=!1,a=0,c=Math.PI*2){super(),this.type="CylinderGeometry",this.parameters={radiusTop:e,radiusBottom:t,height:n,radialSegments:r,heightSegments:s,openEnded:o,thetaStart:a,thetaLength:c};const l=this;r=Math.floor(r),s=Math.floor(s);const h=[],d=[],f=[],p=[];let _=0;const b=[],g=n/2;let v=0;S(),o===!1&&(e>0&&M(!0),t>0&&M(!1)),this.setIndex(h),this.setAttribute("position",new Mt(d,3)),this.setAttribute("normal",new Mt(f,3)),this.setAttribute("uv",new Mt(p,2));function S(){const E=new X,C=new X;let A=0;const m=(t-e)/n;for(let T=0;T<=s;T++){const O=[],D=T/s,F=D*(t-e)+e;for(let V=0;V<=r;V++){const J=V/r,k=J*c+a,q=Math.sin(k),re=Math.cos(k);C.x=F*q,C.y=-D*n+g,C.z=F*re,d.push(C.x,C.y,C.z),E.set(q,m,re).normalize(),f.push(E.x,E.y,E.z),p.push(J,1-D),O.push(_++)}b.push(O)}for(let T=0;T<r;T++)for(let O=0;O<s;O++){const D=b[O][T],F=b[O+1][T],V=b[O+1][T+1],J=b[O][T+1];(e>0||O!==0)&&(h.push(D,F,J),A+=3),(t>0||O!==s-1)&&(h.push(F,V,J),A+=3)}l.addGroup(v,A,0),v+=A}function M(E){const C=_,A=new nt,m=new X;let T=0;const O=E===!0?e:t,D=E===!0?1:-1;for(let V=1;V<=r;V++)d.push(0,g*D,0),f.push(0,D,0),p.push(.5,.5),_++;const F=_;for(let V=0;V<=r;V++){const k=V/r*c+a,q=Math.cos(k),re=Math.sin(k);m.x=O*re,m.y=g*D,m.z=O*q,d.push(m.x,m.y,m.z),f.push(0,D,0),A.x=q*.5+.5,A.y=re*.5*D+.5,p.push(A.x,A.y),_++}for(let V=0;V<r;V++){const J=C+V,k=F+V;E===!0?h.push(k,k+1,J):h.push(k+1,k,J),T+=3}l.addGroup(v,T,E===!0?1:2),v+=T}}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}static fromJSON(e){return new qn(e.radiusTop,e.radiusBottom,e.height,e.radialSegments,e.heightSegments,e.openEnded,e.thetaStart,e.thetaLength)}}class $f extends hn{constructor(e=[],t=[],n=1,r=0){super(),this.type="PolyhedronGeometry",this.parameters={vertices:e,indices:t,radius:n,detail:r};const s=[],o=[];a(r),l(n),h(),this.setAttribute("position",new Mt(s,3)),this.setAttribute("normal",new Mt(s.slice(),3)),this.setAttribute("uv",new Mt(o,2)),r===0?this.computeVertexNormals():this.normalizeNormals();function a(S){const M=new X,E=new X,C=new X;for(let A=0;A<t.length;A+=3)p(t[A+0],M),p(t[A+1],E),p(t[A+2],C),c(M,E,C,S)}function c(S,M,E,C){const A=C+1,m=[];for(let T=0;T<=A;T++){m[T]=[];const O=S.clone().lerp(E,T/A),D=M.clone().lerp(E,T/A),F=A-T;for(let V=0;V<=F;V++)V===0&&T===A?m[T][V]=O:m[T][V]=O.clone().lerp(D,V/F)}for(let T=0;T<A;T++)for(let O=0;O<2*(A-T)-1;O++){const D=Math.floor(O/2);O%2===0?(f(m[T][D+1]),f(m[T+1][D]),f(m[T][D])):(f(m[T][D+1]),f(m[T+1][D+1]),f(m[T+1][D]))}}function l(S){const M=new X;for(let E=0;E<s.length;E+=3)M.x=s[E+0],M.y=s[E+1],M.z=s[E+2],M.normalize().multiplyScalar(S),s[E+0]=M.x,s[E+1]=M.y,s[E+2]=M.z}function h(){const S=new X;for(let M=0;M<s.length;M+=3){S.x=s[M+0],S.y=s[M+1],S.z=s[M+2];const E=g(S)/2/Math.PI+.5,C=v(S)/Math.PI+.5;o.push(E,1-C)}_(),d()}function d(){for(let S=0;S<o.length;S+=6){const M=o[S+0],E=o[S+2],C=o[S+4],A=Math.max(M,E,C),m=Math.min(M,E,C);A>.9&&m<.1&&(M<.2&&(o[S+0]+=1),E<.2&&(o[S+2]+=1),C<.2&&(o[S+4]+=1))}}function f(S){s.push(S.x,S.y,S.z)}function p(S,M){const E=S*3;M.x=e[E+0],M.y=e[E+1],M.z=e[E+2]}function _(){const S=new X,M=new X,E=new X,C=new X,A=new nt,m=new nt,T=new nt;for(let O=0,D=0;O<s.length;O+=9,D+=6){S.set(s[O+0],s[O+1],s[O+2]),M.set(s[O+3],s[O+4],s[O+5]),E.set(s[O+6],s[O+7],s[O+8]),A.set(o[D+0],o[D+1]),m.set(o[D+2],o[D+3]),T.set(o[D+4],o[D+5]),C.copy(S).add(M).add(E).divideScalar(3);const F=g(C);b(A,D+0,S,F),b(m,D+2,M,F),b(T,D+4,E,F)}}function b(S,M,E,C){C<0&&S.x===1&&(o[M]=S.x-1),E.x===0&&E.z===0&&(o[M]=C/2/Math.PI+.5)}function g(S){return Math.atan2(S.z,-S.x)}function v(S){return Math.atan2(-S.y,Math.sqrt(S.x*S.x+S.z*S.z))}}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}static fromJSON(e){return new $f(e.vertices,e.indices,e.radius,e.detail)}}const al=new X,ll=new X,Hu=new X,cl=new Ai;class bm extends hn{constructor(e=null,t=1){if(super(),this.type="EdgesGeometry",this.parameters={geometry:e,thresholdAngle:t},e!==null){const r=Math.pow(10,4),s=Math.cos(ho*t),o=e.getIndex(),a=e.getAttribute("position"),c=o?o.count:a.count,l=[0,0,0],h=["a","b","c"],d=new Array(3),f=new Map,p=[];for(let _=0;_<c;_+=3){o?(l[0]=o.getX(_),l[1]=o.getX(_+1),l[2]=o.getX(_+2)):(l[0]=_,l[1]=_+1,l[2]=_+2);const{a:b,b:g,c:v}=cl;if(b.fromBufferAttribute(a,l[0]),g.fromBufferAttribute(a,l[1]),v.fromBufferAttribute(a,l[2]),cl.getNormal(Hu),d[0]=`${Math.round(b.x*r)},${Math.round(b.y*r)},${Math.round(b.z*r)}`,d[1]=`${Math.round(g.x*r)},${Math.round(g.y*r)},${Math.round(g.z*r)}`,d[2]=`${Math.round(v.x*r)},${Math.round(v.y*r)},${Math.round(v.z*r)}`,!(d[0]===d[1]||d[1]===d[2]||d[2]===d[0]))for(let S=0;S<3;S++){const M=(S+1)%3,E=d[S],C=d[M],A=cl[h[S]],m=cl[h[M]],T=`${E}_${C}`,O=`${C}_${E}`,D=f.get(O);D?(Hu.dot(D.normal)<=s&&(p.push(A.x,A.y,A.z),p.push(m.x,m.y,m.z)),f.set(O,null)):f.has(T)||f.set(T,{index0:l[S],index1:l[M],normal:Hu.clone()})}}for(const _ of f.values())if(_){const{index0:b,index1:g}=_;al.fromBufferAttribute(a,b),ll.fromBufferAttribute(a,g),p.push(al.x,al.y,al.z),p.push(ll.x,ll.y,ll.z)}this.setAttribute("position",new Mt(p,3))}}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}}class oo extends $f{constructor(e=1,t=0){const n=[1,0,0,-1,0,0,0,1,0,0,-1,0,0,0,1,0,0,-1],r=[0,2,4,0,4,3,0,3,5,0,5,2,1,2,5,1,5,3,1,3,4,1,4,2];super(n,r,e,t),this.type="OctahedronGeometry",this.parameters={radius:e,detail:t}}static fromJSON(e){return new oo(e.radius,e.detail)}}class Ma extends hn{constructor(e=1,t=1,n=1,r=1){super(),this.type="PlaneGeometry",this.parameters={width:e,height:t,widthSegments:n,heightSegments:r};const s=e/2,o=t/2,a=Math.floor(n),c=Math.floor(r),l=a+1,h=c+1,d=e/a,f=t/c,p=[],_=[],b=[],g=[];for(let v=0;v<h;v++){const S=v*f-o;for(let M=0;M<l;M++){const E=M*d-s;_.push(E,-S,0),b.push(0,0,1),g.push(M/a),g.push(1-v/c)}}for(let v=0;v<c;v++)for(let S=0;S<a;S++){const M=S+l*v,E=S+l*(v+1),C=S+1+l*(v+1),A=S+1+l*v;p.push(M,E,A),p.push(E,C,A)}this.setIndex(p),this.setAttribute("position",new Mt(_,3)),this.setAttribute("normal",new Mt(b,3)),this.setAttribute("uv",new Mt(g,2))}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}static fromJSON(e){return new Ma(e.width,e.height,e.widthSegments,e.heightSegments)}}class _c extends hn{constructor(e=1,t=32,n=16,r=0,s=Math.PI*2,o=0,a=Math.PI){super(),this.type="SphereGeometry",this.parameters={radius:e,widthSegments:t,heightSegments:n,phiStart:r,phiLength:s,thetaStart:o,thetaLength:a},t=Math.max(3,Math.floor(t)),n=Math.max(2,Math.floor(n));const c=Math.min(o+a,Math.PI);let l=0;const h=[],d=new X,f=new X,p=[],_=[],b=[],g=[];for(let v=0;v<=n;v++){const S=[],M=v/n,E=o+M*a,C=e*Math.cos(E),A=Math.sqrt(e*e-C*C);let m=0;v===0&&o===0?m=.5/t:v===n&&c===Math.PI&&(m=-.5/t);for(let T=0;T<=t;T++){const O=T/t,D=r+O*s;d.x=-A*Math.cos(D),d.y=C,d.z=A*Math.sin(D),_.push(d.x,d.y,d.z),f.copy(d).normalize(),b.push(f.x,f.y,f.z),g.push(O+m,1-M),S.push(l++)}h.push(S)}for(let v=0;v<n;v++)for(let S=0;S<t;S++){const M=h[v][S+1],E=h[v][S],C=h[v+1][S],A=h[v+1][S+1];(v!==0||o>0)&&p.push(M,E,A),(v!==n-1||c<Math.PI)&&p.push(E,C,A)}this.setIndex(p),this.setAttribute("position",new Mt(_,3)),this.setAttribute("normal",new Mt(b,3)),this.setAttribute("uv",new Mt(g,2))}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}static fromJSON(e){return new _c(e.radius,e.widthSegments,e.heightSegments,e.phiStart,e.phiLength,e.thetaStart,e.thetaLength)}}class gs extends hn{constructor(e=1,t=.4,n=12,r=48,s=Math.PI*2,o=0,a=Math.PI*2){super(),this.type="TorusGeometry",this.parameters={radius:e,tube:t,radialSegments:n,tubularSegments:r,arc:s,thetaStart:o,thetaLength:a},n=Math.floor(n),r=Math.floor(r);const c=[],l=[],h=[],d=[],f=new X,p=new X,_=new X;for(let b=0;b<=n;b++){const g=o+b/n*a;for(let v=0;v<=r;v++){const S=v/r*s;p.x=(e+t*Math.cos(g))*Math.cos(S),p.y=(e+t*Math.cos(g))*Math.sin(S),p.z=t*Math.sin(g),l.push(p.x,p.y,p.z),f.x=e*Math.cos(S),f.y=e*Math.sin(S),_.subVectors(p,f).normalize(),h.push(_.x,_.y,_.z),d.push(v/r),d.push(b/n)}}for(let b=1;b<=n;b++)for(let g=1;g<=r;g++){const v=(r+1)*b+g-1,S=(r+1)*(b-1)+g-1,M=(r+1)*(b-1)+g,E=(r+1)*b+g;c.push(v,S,E),c.push(S,M,E)}this.setIndex(c),this.setAttribute("position",new Mt(l,3)),this.setAttribute("normal",new Mt(h,3)),this.setAttribute("uv",new Mt(d,2))}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}static fromJSON(e){return new gs(e.radius,e.tube,e.radialSegments,e.tubularSegments,e.arc,e.thetaStart,e.thetaLength)}}class uM extends hn{constructor(e=null){if(super(),this.type="WireframeGeometry",this.parameters={geometry:e},e!==null){const t=[],n=new Set,r=new X,s=new X;if(e.index!==null){const o=e.attributes.position,a=e.index;let c=e.groups;c.length===0&&(c=[{start:0,count:a.count,materialIndex:0}]);for(let l=0,h=c.length;l<h;++l){const d=c[l],f=d.start,p=d.count;for(let _=f,b=f+p;_<b;_+=3)for(let g=0;g<3;g++){const v=a.getX(_+g),S=a.getX(_+(g+1)%3);r.fromBufferAttribute(o,v),s.fromBufferAttribute(o,S),Em(r,s,n)===!0&&(t.push(r.x,r.y,r.z),t.push(s.x,s.y,s.z))}}}else{const o=e.attributes.position;for(let a=0,c=o.count/3;a<c;a++)for(let l=0;l<3;l++){const h=3*a+l,d=3*a+(l+1)%3;r.fromBufferAttribute(o,h),s.fromBufferAttribute(o,d),Em(r,s,n)===!0&&(t.push(r.x,r.y,r.z),t.push(s.x,s.y,s.z))}}this.setAttribute("position",new Mt(t,3))}}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}}function Em(i,e,t){const n=`${i.x},${i.y},${i.z}-${e.x},${e.y},${e.z}`,r=`${e.x},${e.y},${e.z}-${i.x},${i.y},${i.z}`;return t.has(n)===!0||t.has(r)===!0?!1:(t.add(n),t.add(r),!0)}function So(i){const e={};for(const t in i){e[t]={};for(const n in i[t]){const r=i[t][n];if(wm(r))r.isRenderTargetTexture?(Qe("UniformsUtils: Textures of render targets cannot be cloned via cloneUniforms() or mergeUniforms()."),e[t][n]=null):e[t][n]=r.clone();else if(Array.isArray(r))if(wm(r[0])){const s=[];for(let o=0,a=r.length;o<a;o++)s[o]=r[o].clone();e[t][n]=s}else e[t][n]=r.slice();else e[t][n]=r}}return e}function ei(i){const e={};for(let t=0;t<i.length;t++){const n=So(i[t]);for(const r in n)e[r]=n[r]}return e}function wm(i){return i&&(i.isColor||i.isMatrix3||i.isMatrix4||i.isVector2||i.isVector3||i.isVector4||i.isTexture||i.isQuaternion)}function hM(i){const e=[];for(let t=0;t<i.length;t++)e.push(i[t].clone());return e}function v0(i){const e=i.getRenderTarget();return e===null?i.outputColorSpace:e.isXRRenderTarget===!0?e.texture.colorSpace:xt.workingColorSpace}const Kf={clone:So,merge:ei};var fM=`void main() {
	gl_Position = projectionMatrix * modelViewMatrix * vec4( position, 1.0 );
}`,dM=`void main() {
	gl_FragColor = vec4( 1.0, 0.0, 0.0, 1.0 );
}`;class Qr extends Es{constructor(e){super(),this.isShaderMaterial=!0,this.type="ShaderMaterial",this.defines={},this.uniforms={},this.uniformsGroups=[],this.vertexShader=fM,this.fragmentShader=dM,this.linewidth=1,this.wireframe=!1,this.wireframeLinewidth=1,this.fog=!1,this.lights=!1,this.clipping=!1,this.forceSinglePass=!0,this.extensions={clipCullDistance:!1,multiDraw:!1},this.defaultAttributeValues={color:[1,1,1],uv:[0,0],uv1:[0,0]},this.index0AttributeName=void 0,this.uniformsNeedUpdate=!1,this.glslVersion=null,e!==void 0&&this.setValues(e)}copy(e){return super.copy(e),this.fragmentShader=e.fragmentShader,this.vertexShader=e.vertexShader,this.uniforms=So(e.uniforms),this.uniformsGroups=hM(e.uniformsGroups),this.defines=Object.assign({},e.defines),this.wireframe=e.wireframe,this.wireframeLinewidth=e.wireframeLinewidth,this.fog=e.fog,this.lights=e.lights,this.clipping=e.clipping,this.extensions=Object.assign({},e.extensions),this.glslVersion=e.glslVersion,this.defaultAttributeValues=Object.assign({},e.defaultAttributeValues),this.index0AttributeName=e.index0AttributeName,this.uniformsNeedUpdate=e.uniformsNeedUpdate,this}toJSON(e){const t=super.toJSON(e);t.glslVersion=this.glslVersion,t.uniforms={};for(const r in this.uniforms){const o=this.uniforms[r].value;o&&o.isTexture?t.uniforms[r]={type:"t",value:o.toJSON(e).uuid}:o&&o.isColor?t.uniforms[r]={type:"c",value:o.getHex()}:o&&o.isVector2?t.uniforms[r]={type:"v2",value:o.toArray()}:o&&o.isVector3?t.uniforms[r]={type:"v3",value:o.toArray()}:o&&o.isVector4?t.uniforms[r]={type:"v4",value:o.toArray()}:o&&o.isMatrix3?t.uniforms[r]={type:"m3",value:o.toArray()}:o&&o.isMatrix4?t.uniforms[r]={type:"m4",value:o.toArray()}:t.uniforms[r]={value:o}}Object.keys(this.defines).length>0&&(t.defines=this.defines),t.vertexShader=this.vertexShader,t.fragmentShader=this.fragmentShader,t.lights=this.lights,t.clipping=this.clipping;const n={};for(const r in this.extensions)this.extensions[r]===!0&&(n[r]=!0);return Object.keys(n).length>0&&(t.extensions=n),t}fromJSON(e,t){if(super.fromJSON(e,t),e.uniforms!==void 0)for(const n in e.uniforms){const r=e.uniforms[n];switch(this.uniforms[n]={},r.type){case"t":this.uniforms[n].value=t[r.value]||null;break;case"c":this.uniforms[n].value=new ht().setHex(r.value);break;case"v2":this.uniforms[n].value=new nt().fromArray(r.value);break;case"v3":this.uniforms[n].value=new X().fromArray(r.value);break;case"v4":this.uniforms[n].value=new Wt().fromArray(r.value);break;case"m3":this.uniforms[n].value=new at().fromArray(r.value);break;case"m4":this.uniforms[n].value=new yt().fromArray(r.value);break;default:this.uniforms[n].value=r.value}}if(e.defines!==void 0&&(this.defines=e.defines),e.vertexShader!==void 0&&(this.vertexShader=e.vertexShader),e.fragmentShader!==void 0&&(this.fragmentShader=e.fragmentShader),e.glslVersion!==void 0&&(this.glslVersion=e.glslVersion),e.extensions!==void 0)for(const n in e.extensions)this.extensions[n]=e.extensions[n];return e.lights!==void 0&&(this.lights=e.lights),e.clipping!==void 0&&(this.clipping=e.clipping),this}}class pM extends Qr{constructor(e){super(e),this.isRawShaderMaterial=!0,this.type="RawShaderMaterial"}}class Gu extends Es{constructor(e){super(),this.isMeshLambertMaterial=!0,this.type="MeshLambertMaterial",this.color=new ht(16777215),this.map=null,this.lightMap=null,this.lightMapIntensity=1,this.aoMap=null,this.aoMapIntensity=1,this.emissive=new ht(0),this.emissiveIntensity=1,this.emissiveMap=null,this.bumpMap=null,this.bumpScale=1,this.normalMap=null,this.normalMapType=of,this.normalScale=new nt(1,1),this.displacementMap=null,this.displacementScale=1,this.displacementBias=0,this.specularMap=null,this.alphaMap=null,this.envMap=null,this.envMapRotation=new Ar,this.combine=If,this.reflectivity=1,this.envMapIntensity=1,this.refractionRatio=.98,this.wireframe=!1,this.wireframeLinewidth=1,this.wireframeLinecap="round",this.wireframeLinejoin="round",this.flatShading=!1,this.fog=!0,this.setValues(e)}copy(e){return super.copy(e),this.color.copy(e.color),this.map=e.map,this.lightMap=e.lightMap,this.lightMapIntensity=e.lightMapIntensity,this.aoMap=e.aoMap,this.aoMapIntensity=e.aoMapIntensity,this.emissive.copy(e.emissive),this.emissiveMap=e.emissiveMap,this.emissiveIntensity=e.emissiveIntensity,this.bumpMap=e.bumpMap,this.bumpScale=e.bumpScale,this.normalMap=e.normalMap,this.normalMapType=e.normalMapType,this.normalScale.copy(e.normalScale),this.displacementMap=e.displacementMap,this.displacementScale=e.displacementScale,this.displacementBias=e.displacementBias,this.specularMap=e.specularMap,this.alphaMap=e.alphaMap,this.envMap=e.envMap,this.envMapRotation.copy(e.envMapRotation),this.combine=e.combine,this.reflectivity=e.reflectivity,this.envMapIntensity=e.envMapIntensity,this.refractionRatio=e.refractionRatio,this.wireframe=e.wireframe,this.wireframeLinewidth=e.wireframeLinewidth,this.wireframeLinecap=e.wireframeLinecap,this.wireframeLinejoin=e.wireframeLinejoin,this.flatShading=e.flatShading,this.fog=e.fog,this}}class mM extends Es{constructor(e){super(),this.isMeshDepthMaterial=!0,this.type="MeshDepthMaterial",this.depthPacking=fS,this.map=null,this.alphaMap=null,this.displacementMap=null,this.displacementScale=1,this.displacementBias=0,this.wireframe=!1,this.wireframeLinewidth=1,this.setValues(e)}copy(e){return super.copy(e),this.depthPacking=e.depthPacking,this.map=e.map,this.alphaMap=e.alphaMap,this.displacementMap=e.displacementMap,this.displacementScale=e.displacementScale,this.displacementBias=e.displacementBias,this.wireframe=e.wireframe,this.wireframeLinewidth=e.wireframeLinewidth,this}}class gM extends Es{constructor(e){super(),this.isMeshDistanceMaterial=!0,this.type="MeshDistanceMaterial",this.map=null,this.alphaMap=null,this.displacementMap=null,this.displacementScale=1,this.displacementBias=0,this.setValues(e)}copy(e){return super.copy(e),this.map=e.map,this.alphaMap=e.alphaMap,this.displacementMap=e.displacementMap,this.displacementScale=e.displacementScale,this.displacementBias=e.displacementBias,this}}class x0 extends fn{static registerNode(e){this.prototype._lightNode=e}constructor(e,t=1){super(),this.isLight=!0,this.type="Light",this.color=new ht(e),this.intensity=t}copy(e,t){return super.copy(e,t),this.color.copy(e.color),this.intensity=e.intensity,this}toJSON(e){const t=super.toJSON(e);return t.object.color=this.color.getHex(),t.object.intensity=this.intensity,t}}class _M extends x0{constructor(e,t,n){super(e,n),this.isHemisphereLight=!0,this.type="HemisphereLight",this.position.copy(fn.DEFAULT_UP),this.updateMatrix(),this.groundColor=new ht(t)}copy(e,t){return super.copy(e,t),this.groundColor.copy(e.groundColor),this}toJSON(e){const t=super.toJSON(e);return t.object.groundColor=this.groundColor.getHex(),t}}const Vu=new yt,Tm=new X,Am=new X;class vM{constructor(e){this.camera=e,this.intensity=1,this.bias=0,this.biasNode=null,this.normalBias=0,this.radius=1,this.blurSamples=8,this.mapSize=new nt(512,512),this.mapType=vi,this.map=null,this.mapPass=null,this.matrix=new yt,this.autoUpdate=!0,this.needsUpdate=!1,this._frustum=new va,this._frameExtents=new nt(1,1),this._viewportCount=1,this._viewports=[new Wt(0,0,1,1)]}getViewportCount(){return this._viewportCount}getCamera(){return this.camera}getFrustum(){return this._frustum}updateMatrices(e){const t=this.camera;Tm.setFromMatrixPosition(e.matrixWorld),t.position.copy(Tm),Am.setFromMatrixPosition(e.target.matrixWorld),t.lookAt(Am),t.updateMatrixWorld(),this._updateMatrix(t,this.matrix,this._frustum)}_updateMatrix(e,t,n,r){Vu.multiplyMatrices(e.projectionMatrix,e.matrixWorldInverse),n.setFromProjectionMatrix(Vu,e.coordinateSystem,e.reversedDepth);const s=this._frameExtents,o=r?r.z/s.x:1,a=r?r.w/s.y:1,c=r?r.x/s.x:0,l=r?r.y/s.y:0;e.coordinateSystem===ga||e.reversedDepth?t.set(.5*o,0,0,.5*o+c,0,.5*a,0,.5*a+l,0,0,1,0,0,0,0,1):t.set(.5*o,0,0,.5*o+c,0,.5*a,0,.5*a+l,0,0,.5,.5,0,0,0,1),t.multiply(Vu)}getViewport(e){return this._viewports[e]}getFrameExtents(){return this._frameExtents}dispose(){this.map&&this.map.dispose(),this.mapPass&&this.mapPass.dispose()}copy(e){return this.camera=e.camera.clone(),this.intensity=e.intensity,this.bias=e.bias,this.radius=e.radius,this.autoUpdate=e.autoUpdate,this.needsUpdate=e.needsUpdate,this.normalBias=e.normalBias,this.blurSamples=e.blurSamples,this.mapSize.copy(e.mapSize),this.mapType=e.mapType,this.biasNode=e.biasNode,this}clone(){return new this.constructor().copy(this)}toJSON(){const e={};return e.intensity=this.intensity,e.bias=this.bias,e.normalBias=this.normalBias,e.radius=this.radius,e.blurSamples=this.blurSamples,e.mapSize=this.mapSize.toArray(),e.mapType=this.mapType,e.camera=this.camera.toJSON(!1).object,delete e.camera.matrix,e}}const ul=new X,hl=new Fn,Zi=new X;class y0 extends fn{constructor(){super(),this.isCamera=!0,this.type="Camera",this.matrixWorldInverse=new yt,this.projectionMatrix=new yt,this.projectionMatrixInverse=new yt,this.coordinateSystem=Hi,this._reversedDepth=!1}get reversedDepth(){return this._reversedDepth}copy(e,t){return super.copy(e,t),this.matrixWorldInverse.copy(e.matrixWorldInverse),this.projectionMatrix.copy(e.projectionMatrix),this.projectionMatrixInverse.copy(e.projectionMatrixInverse),this.coordinateSystem=e.coordinateSystem,this}getWorldDirection(e){return super.getWorldDirection(e).negate()}updateMatrixWorld(e){super.updateMatrixWorld(e),this.matrixWorld.decompose(ul,hl,Zi),Zi.x===1&&Zi.y===1&&Zi.z===1?this.matrixWorldInverse.copy(this.matrixWorld).invert():this.matrixWorldInverse.compose(ul,hl,Zi.set(1,1,1)).invert()}updateWorldMatrix(e,t,n=!1){super.updateWorldMatrix(e,t,n),this.matrixWorld.decompose(ul,hl,Zi),Zi.x===1&&Zi.y===1&&Zi.z===1?this.matrixWorldInverse.copy(this.matrixWorld).invert():this.matrixWorldInverse.compose(ul,hl,Zi.set(1,1,1)).invert()}clone(){return new this.constructor().copy(this)}}const Hr=new X,Rm=new nt,Cm=new nt;class ki extends y0{constructor(e=50,t=1,n=.1,r=2e3){super(),this.isPerspectiveCamera=!0,this.type="PerspectiveCamera",this.fov=e,this.zoom=1,this.near=n,this.far=r,this.focus=10,this.aspect=t,this.view=null,this.filmGauge=35,this.filmOffset=0,this.updateProjectionMatrix()}copy(e,t){return super.copy(e,t),this.fov=e.fov,this.zoom=e.zoom,this.near=e.near,this.far=e.far,this.focus=e.focus,this.aspect=e.aspect,this.view=e.view===null?null:Object.assign({},e.view),this.filmGauge=e.filmGauge,this.filmOffset=e.filmOffset,this}setFocalLength(e){const t=.5*this.getFilmHeight()/e;this.fov=_a*2*Math.atan(t),this.updateProjectionMatrix()}getFocalLength(){const e=Math.tan(ho*.5*this.fov);return .5*this.getFilmHeight()/e}getEffectiveFOV(){return _a*2*Math.atan(Math.tan(ho*.5*this.fov)/this.zoom)}getFilmWidth(){return this.filmGauge*Math.min(this.aspect,1)}getFilmHeight(){return this.filmGauge/Math.max(this.aspect,1)}getViewBounds(e,t,n){Hr.set(-1,-1,.5).applyMatrix4(this.projectionMatrixInverse),t.set(Hr.x,Hr.y).multiplyScalar(-e/Hr.z),Hr.set(1,1,.5).applyMatrix4(this.projectionMatrixInverse),n.set(Hr.x,Hr.y).multiplyScalar(-e/Hr.z)}getViewSize(e,t){return this.getViewBounds(e,Rm,Cm),t.subVectors(Cm,Rm)}setViewOffset(e,t,n,r,s,o){this.aspect=e/t,this.view===null&&(this.view={enabled:!0,fullWidth:1,fullHeight:1,offsetX:0,offsetY:0,width:1,height:1}),this.view.enabled=!0,this.view.fullWidth=e,this.view.fullHeight=t,this.view.offsetX=n,this.view.offsetY=r,this.view.width=s,this.view.height=o,this.updateProjectionMatrix()}clearViewOffset(){this.view!==null&&(this.view.enabled=!1),this.updateProjectionMatrix()}updateProjectionMatrix(){const e=this.near;let t=e*Math.tan(ho*.5*this.fov)/this.zoom,n=2*t,r=this.aspect*n,s=-.5*r;const o=this.view;if(this.view!==null&&this.view.enabled){const c=o.fullWidth,l=o.fullHeight;s+=o.offsetX*r/c,t-=o.offsetY*n/l,r*=o.width/c,n*=o.height/l}const a=this.filmOffset;a!==0&&(s+=e*a/this.getFilmWidth()),this.projectionMatrix.makePerspective(s,s+r,t,t-n,e,this.far,this.coordinateSystem,this.reversedDepth),this.projectionMatrixInverse.copy(this.projectionMatrix).invert()}toJSON(e){const t=super.toJSON(e);return t.object.fov=this.fov,t.object.zoom=this.zoom,t.object.near=this.near,t.object.far=this.far,t.object.focus=this.focus,t.object.aspect=this.aspect,this.view!==null&&(t.object.view=Object.assign({},this.view)),t.object.filmGauge=this.filmGauge,t.object.filmOffset=this.filmOffset,t}}class S0 extends y0{constructor(e=-1,t=1,n=1,r=-1,s=.1,o=2e3){super(),this.isOrthographicCamera=!0,this.type="OrthographicCamera",this.zoom=1,this.view=null,this.left=e,this.right=t,this.top=n,this.bottom=r,this.near=s,this.far=o,this.updateProjectionMatrix()}copy(e,t){return super.copy(e,t),this.left=e.left,this.right=e.right,this.top=e.top,this.bottom=e.bottom,this.near=e.near,this.far=e.far,this.zoom=e.zoom,this.view=e.view===null?null:Object.assign({},e.view),this}setViewOffset(e,t,n,r,s,o){this.view===null&&(this.view={enabled:!0,fullWidth:1,fullHeight:1,offsetX:0,offsetY:0,width:1,height:1}),this.view.enabled=!0,this.view.fullWidth=e,this.view.fullHeight=t,this.view.offsetX=n,this.view.offsetY=r,this.view.width=s,this.view.height=o,this.updateProjectionMatrix()}clearViewOffset(){this.view!==null&&(this.view.enabled=!1),this.updateProjectionMatrix()}updateProjectionMatrix(){const e=(this.right-this.left)/(2*this.zoom),t=(this.top-this.bottom)/(2*this.zoom),n=(this.right+this.left)/2,r=(this.top+this.bottom)/2;let s=n-e,o=n+e,a=r+t,c=r-t;if(this.view!==null&&this.view.enabled){const l=(this.right-this.left)/this.view.fullWidth/this.zoom,h=(this.top-this.bottom)/this.view.fullHeight/this.zoom;s+=l*this.view.offsetX,o=s+l*this.view.width,a-=h*this.view.offsetY,c=a-h*this.view.height}this.projectionMatrix.makeOrthographic(s,o,a,c,this.near,this.far,this.coordinateSystem,this.reversedDepth),this.projectionMatrixInverse.copy(this.projectionMatrix).invert()}toJSON(e){const t=super.toJSON(e);return t.object.zoom=this.zoom,t.object.left=this.left,t.object.right=this.right,t.object.top=this.top,t.object.bottom=this.bottom,t.object.near=this.near,t.object.far=this.far,this.view!==null&&(t.object.view=Object.assign({},this.view)),t}}class xM extends vM{constructor(){super(new S0(-5,5,5,-5,.5,500)),this.isDirectionalLightShadow=!0}}class yM extends x0{constructor(e,t){super(e,t),this.isDirectionalLight=!0,this.type="DirectionalLight",this.position.copy(fn.DEFAULT_UP),this.updateMatrix(),this.target=new fn,this.shadow=new xM}dispose(){super.dispose(),this.shadow.dispose()}copy(e){return super.copy(e),this.target=e.target.clone(),this.shadow=e.shadow.clone(),this}toJSON(e){const t=super.toJSON(e);return t.object.shadow=this.shadow.toJSON(),t.object.target=this.target.uuid,t}}class SM extends hn{constructor(){super(),this.isInstancedBufferGeometry=!0,this.type="InstancedBufferGeometry",this.instanceCount=1/0}copy(e){return super.copy(e),this.instanceCount=e.instanceCount,this}toJSON(){const e=super.toJSON();return e.instanceCount=this.instanceCount,e.isInstancedBufferGeometry=!0,e}}const Ks=-90,Zs=1;class lf extends fn{constructor(e,t,n){super(),this.type="CubeCamera",this.renderTarget=n,this.coordinateSystem=null,this.activeMipmapLevel=0;const r=new ki(Ks,Zs,e,t);r.layers=this.layers,this.add(r);const s=new ki(Ks,Zs,e,t);s.layers=this.layers,this.add(s);const o=new ki(Ks,Zs,e,t);o.layers=this.layers,this.add(o);const a=new ki(Ks,Zs,e,t);a.layers=this.layers,this.add(a);const c=new ki(Ks,Zs,e,t);c.layers=this.layers,this.add(c);const l=new ki(Ks,Zs,e,t);l.layers=this.layers,this.add(l)}updateCoordinateSystem(){const e=this.coordinateSystem,t=this.children.concat(),[n,r,s,o,a,c]=t;for(const l of t)this.remove(l);if(e===Hi)n.up.set(0,1,0),n.lookAt(1,0,0),r.up.set(0,1,0),r.lookAt(-1,0,0),s.up.set(0,0,-1),s.lookAt(0,1,0),o.up.set(0,0,1),o.lookAt(0,-1,0),a.up.set(0,1,0),a.lookAt(0,0,1),c.up.set(0,1,0),c.lookAt(0,0,-1);else if(e===ga)n.up.set(0,-1,0),n.lookAt(-1,0,0),r.up.set(0,-1,0),r.lookAt(1,0,0),s.up.set(0,0,1),s.lookAt(0,1,0),o.up.set(0,0,-1),o.lookAt(0,-1,0),a.up.set(0,-1,0),a.lookAt(0,0,1),c.up.set(0,-1,0),c.lookAt(0,0,-1);else throw new Error("THREE.CubeCamera.updateCoordinateSystem(): Invalid coordinate system: "+e);for(const l of t)this.add(l),l.updateMatrixWorld()}update(e,t){this.parent===null&&this.updateMatrixWorld();const{renderTarget:n,activeMipmapLevel:r}=this;this.coordinateSystem!==e.coordinateSystem&&(this.coordinateSystem=e.coordinateSystem,this.updateCoordinateSystem());const[s,o,a,c,l,h]=this.children,d=e.getRenderTarget(),f=e.getActiveCubeFace(),p=e.getActiveMipmapLevel(),_=e.xr.enabled;e.xr.enabled=!1;const b=n.texture.mipmapsAutoUpdate;n.texture.mipmapsAutoUpdate=!1;let g=!1;e.isWebGLRenderer===!0?g=e.state.buffers.depth.getReversed():g=e.reversedDepthBuffer,e.setRenderTarget(n,0,r),g&&e.autoClear===!1&&e.clearDepth(),e.render(t,s),e.setRenderTarget(n,1,r),g&&e.autoClear===!1&&e.clearDepth(),e.render(t,o),e.setRenderTarget(n,2,r),g&&e.autoClear===!1&&e.clearDepth(),e.render(t,a),e.setRenderTarget(n,3,r),g&&e.autoClear===!1&&e.clearDepth(),e.render(t,c),e.setRenderTarget(n,4,r),g&&e.autoClear===!1&&e.clearDepth(),e.render(t,l),n.texture.mipmapsAutoUpdate=b,e.setRenderTarget(n,5,r),g&&e.autoClear===!1&&e.clearDepth(),e.render(t,h),e.setRenderTarget(d,f,p),e.xr.enabled=_,n.texture.needsPMREMUpdate=!0}}class MM extends ki{constructor(e=[]){super(),this.isArrayCamera=!0,this.isMultiViewCamera=!1,this.cameras=e,this.perCameraFrustumCulled=!1}}class cf extends nM{constructor(e,t,n=1){super(e,t),this.isInstancedInterleavedBuffer=!0,this.meshPerAttribute=n}copy(e){return super.copy(e),this.meshPerAttribute=e.meshPerAttribute,this}clone(e){const t=super.clone(e);return t.meshPerAttribute=this.meshPerAttribute,t}toJSON(e){const t=super.toJSON(e);return t.isInstancedInterleavedBuffer=!0,t.meshPerAttribute=this.meshPerAttribute,t}}const Pm=new yt;class bM{constructor(e,t,n=0,r=1/0){this.ray=new Sa(e,t),this.near=n,this.far=r,this.camera=null,this.layers=new Xf,this.params={Mesh:{},Line:{threshold:1},LOD:{},Points:{threshold:1},Sprite:{}}}set(e,t){this.ray.set(e,t)}setFromCamera(e,t){t.isPerspectiveCamera?(this.ray.origin.setFromMatrixPosition(t.matrixWorld),this.ray.direction.set(e.x,e.y,.5).unproject(t).sub(this.ray.origin).normalize(),this.camera=t):t.isOrthographicCamera?(this.ray.origin.set(e.x,e.y,t.projectionMatrix.elements[14]).unproject(t),this.ray.direction.set(0,0,-1).transformDirection(t.matrixWorld),this.camera=t):wt("Raycaster: Unsupported camera type: "+t.type)}setFromXRController(e){return Pm.identity().extractRotation(e.matrixWorld),this.ray.origin.setFromMatrixPosition(e.matrixWorld),this.ray.direction.set(0,0,-1).applyMatrix4(Pm),this}intersectObject(e,t=!0,n=[]){return uf(e,this,n,t),n.sort(Lm),n}intersectObjects(e,t=!0,n=[]){for(let r=0,s=e.length;r<s;r++)uf(e[r],this,n,t);return n.sort(Lm),n}}function Lm(i,e){return i.distance-e.distance}function uf(i,e,t,n){let r=!0;if(i.layers.test(e.layers)&&i.raycast(e,t)===!1&&(r=!1),r===!0&&n===!0){const s=i.children;for(let o=0,a=s.length;o<a;o++)uf(s[o],e,t,!0)}}class Dm{constructor(e=1,t=0,n=0){this.radius=e,this.phi=t,this.theta=n}set(e,t,n){return this.radius=e,this.phi=t,this.theta=n,this}copy(e){return this.radius=e.radius,this.phi=e.phi,this.theta=e.theta,this}makeSafe(){return this.phi=ot(this.phi,1e-6,Math.PI-1e-6),this}setFromVector3(e){return this.setFromCartesianCoords(e.x,e.y,e.z)}setFromCartesianCoords(e,t,n){return this.radius=Math.sqrt(e*e+t*t+n*n),this.radius===0?(this.theta=0,this.phi=0):(this.theta=Math.atan2(e,n),this.phi=Math.acos(ot(t/this.radius,-1,1))),this}clone(){return new this.constructor().copy(this)}}const Im=new X,fl=new X,js=new X,Js=new X,Wu=new X,EM=new X,wM=new X;class TM{constructor(e=new X,t=new X){this.start=e,this.end=t}set(e,t){return this.start.copy(e),this.end.copy(t),this}copy(e){return this.start.copy(e.start),this.end.copy(e.end),this}getCenter(e){return e.addVectors(this.start,this.end).multiplyScalar(.5)}delta(e){return e.subVectors(this.end,this.start)}distanceSq(){return this.start.distanceToSquared(this.end)}distance(){return this.start.distanceTo(this.end)}at(e,t){return this.delta(t).multiplyScalar(e).add(this.start)}closestPointToPointParameter(e,t){Im.subVectors(e,this.start),fl.subVectors(this.end,this.start);const n=fl.dot(fl);if(n===0)return 0;let s=fl.dot(Im)/n;return t&&(s=ot(s,0,1)),s}closestPointToPoint(e,t,n){const r=this.closestPointToPointParameter(e,t);return this.delta(n).multiplyScalar(r).add(this.start)}distanceSqToLine3(e,t=EM,n=wM){const r=10000000000000001e-32;let s,o;const a=this.start,c=e.start,l=this.end,h=e.end;js.subVectors(l,a),Js.subVectors(h,c),Wu.subVectors(a,c);const d=js.dot(js),f=Js.dot(Js),p=Js.dot(Wu);if(d<=r&&f<=r)return t.copy(a),n.copy(c),t.distanceToSquared(n);if(d<=r)s=0,o=p/f,o=ot(o,0,1);else{const _=js.dot(Wu);if(f<=r)o=0,s=ot(-_/d,0,1);else{const b=js.dot(Js),g=d*f-b*b;g!==0?s=ot((b*p-_*f)/g,0,1):s=0,o=(b*s+p)/f,o<0?(o=0,s=ot(-_/d,0,1)):o>1&&(o=1,s=ot((b-_)/d,0,1))}}return t.copy(a).addScaledVector(js,s),n.copy(c).addScaledVector(Js,o),t.distanceToSquared(n)}applyMatrix4(e){return this.start.applyMatrix4(e),this.end.applyMatrix4(e),this}equals(e){return e.start.equals(this.start)&&e.end.equals(this.end)}clone(){return new this.constructor().copy(this)}}class M0 extends es{constructor(e,t=null){super(),this.object=e,this.domElement=t,this.enabled=!0,this.state=-1,this.keys={},this.mouseButtons={LEFT:null,MIDDLE:null,RIGHT:null},this.touches={ONE:null,TWO:null}}connect(e){this.domElement!==null&&this.disconnect(),this.domElement=e}disconnect(){}dispose(){}update(){}}function Nm(i,e,t,n){const r=AM(n);switch(t){case e0:return i*e;case Of:return i*e/r.components*r.byteLength;case kf:return i*e/r.components*r.byteLength;case Ms:return i*e*2/r.components*r.byteLength;case Bf:return i*e*2/r.components*r.byteLength;case t0:return i*e*3/r.components*r.byteLength;case rr:return i*e*4/r.components*r.byteLength;case zf:return i*e*4/r.components*r.byteLength;case Cl:case Pl:return Math.floor((i+3)/4)*Math.floor((e+3)/4)*8;case Ll:case Dl:return Math.floor((i+3)/4)*Math.floor((e+3)/4)*16;case Ph:case Dh:return Math.max(i,16)*Math.max(e,8)/4;case Ch:case Lh:return Math.max(i,8)*Math.max(e,8)/2;case Ih:case Nh:case Fh:case Oh:return Math.floor((i+3)/4)*Math.floor((e+3)/4)*8;case Uh:case $l:case kh:return Math.floor((i+3)/4)*Math.floor((e+3)/4)*16;case Bh:return Math.floor((i+3)/4)*Math.floor((e+3)/4)*16;case zh:return Math.floor((i+4)/5)*Math.floor((e+3)/4)*16;case Hh:return Math.floor((i+4)/5)*Math.floor((e+4)/5)*16;case Gh:return Math.floor((i+5)/6)*Math.floor((e+4)/5)*16;case Vh:return Math.floor((i+5)/6)*Math.floor((e+5)/6)*16;case Wh:return Math.floor((i+7)/8)*Math.floor((e+4)/5)*16;case Xh:return Math.floor((i+7)/8)*Math.floor((e+5)/6)*16;case qh:return Math.floor((i+7)/8)*Math.floor((e+7)/8)*16;case Yh:return Math.floor((i+9)/10)*Math.floor((e+4)/5)*16;case $h:return Math.floor((i+9)/10)*Math.floor((e+5)/6)*16;case Kh:return Math.floor((i+9)/10)*Math.floor((e+7)/8)*16;case Zh:return Math.floor((i+9)/10)*Math.floor((e+9)/10)*16;case jh:return Math.floor((i+11)/12)*Math.floor((e+9)/10)*16;case Jh:return Math.floor((i+11)/12)*Math.floor((e+11)/12)*16;case Qh:case ef:case tf:return Math.ceil(i/4)*Math.ceil(e/4)*16;case nf:case rf:return Math.ceil(i/4)*Math.ceil(e/4)*8;case Kl:case sf:return Math.ceil(i/4)*Math.ceil(e/4)*16}throw new Error(`Unable to determine texture byte length for ${t} format.`)}function AM(i){switch(i){case vi:case Z_:return{byteLength:1,components:1};case ma:case j_:case lr:return{byteLength:2,components:1};case Uf:case Ff:return{byteLength:2,components:4};case ar:case Nf:case zi:return{byteLength:4,components:1};case J_:case Q_:return{byteLength:4,components:3}}throw new Error(`THREE.TextureUtils: Unknown texture type ${i}.`)}typeof __THREE_DEVTOOLS__<"u"&&__THREE_DEVTOOLS__.dispatchEvent(new CustomEvent("register",{detail:{revision:Df}}));typeof window<"u"&&(window.__THREE__?Qe("WARNING: Multiple instances of Three.js being imported."):window.__THREE__=Df);function b0(){let i=null,e=!1,t=null,n=null;function r(s,o){n=i.requestAnimationFrame(r),t(s,o)}return{start:function(){e!==!0&&t!==null&&i!==null&&(n=i.requestAnimationFrame(r),e=!0)},stop:function(){i!==null&&i.cancelAnimationFrame(n),e=!1},setAnimationLoop:function(s){t=s},setContext:function(s){i=s}}}function RM(i){const e=new WeakMap;function t(a,c){const l=a.array,h=a.usage,d=l.byteLength,f=i.createBuffer();i.bindBuffer(c,f),i.bufferData(c,l,h),a.onUploadCallback();let p;if(l instanceof Float32Array)p=i.FLOAT;else if(typeof Float16Array<"u"&&l instanceof Float16Array)p=i.HALF_FLOAT;else if(l instanceof Uint16Array)a.isFloat16BufferAttribute?p=i.HALF_FLOAT:p=i.UNSIGNED_SHORT;else if(l instanceof Int16Array)p=i.SHORT;else if(l instanceof Uint32Array)p=i.UNSIGNED_INT;else if(l instanceof Int32Array)p=i.INT;else if(l instanceof Int8Array)p=i.BYTE;else if(l instanceof Uint8Array)p=i.UNSIGNED_BYTE;else if(l instanceof Uint8ClampedArray)p=i.UNSIGNED_BYTE;else throw new Error("THREE.WebGLAttributes: Unsupported buffer data format: "+l);return{buffer:f,type:p,bytesPerElement:l.BYTES_PER_ELEMENT,version:a.version,size:d}}function n(a,c,l){const h=c.array,d=c.updateRanges;if(i.bindBuffer(l,a),d.length===0)i.bufferSubData(l,0,h);else{d.sort((p,_)=>p.start-_.start);let f=0;for(let p=1;p<d.length;p++){const _=d[f],b=d[p];b.start<=_.start+_.count+1?_.count=Math.max(_.count,b.start+b.count-_.start):(++f,d[f]=b)}d.length=f+1;for(let p=0,_=d.length;p<_;p++){const b=d[p];i.bufferSubData(l,b.start*h.BYTES_PER_ELEMENT,h,b.start,b.count)}c.clearUpdateRanges()}c.onUploadCallback()}function r(a){return a.isInterleavedBufferAttribute&&(a=a.data),e.get(a)}function s(a){a.isInterleavedBufferAttribute&&(a=a.data);const c=e.get(a);c&&(i.deleteBuffer(c.buffer),e.delete(a))}function o(a,c){if(a.isInterleavedBufferAttribute&&(a=a.data),a.isGLBufferAttribute){const h=e.get(a);(!h||h.version<a.version)&&e.set(a,{buffer:a.buffer,type:a.type,bytesPerElement:a.elementSize,version:a.version});return}const l=e.get(a);if(l===void 0)e.set(a,t(a,c));else if(l.version<a.version){if(l.size!==a.array.byteLength)throw new Error("THREE.WebGLAttributes: The size of the buffer attribute's array buffer does not match the original size. Resizing buffer attributes is not supported.");n(l.buffer,a,c),l.version=a.version}}return{get:r,remove:s,update:o}}var CM=`#ifdef USE_ALPHAHASH
	if ( diffuseColor.a < getAlphaHashThreshold( vPosition ) ) discard;
#endif`,PM=`#ifdef USE_ALPHAHASH
	const float ALPHA_HASH_SCALE = 0.05;
	float hash2D( vec2 value ) {
		return fract( 1.0e4 * sin( 17.0 * value.x + 0.1 * value.y ) * ( 0.1 + abs( sin( 13.0 * value.y + value.x ) ) ) );
	}
	float hash3D( vec3 value ) {
		return hash2D( vec2( hash2D( value.xy ), value.z ) );
	}
	float getAlphaHashThreshold( vec3 position ) {
		float maxDeriv = max(
			length( dFdx( position.xyz ) ),
			length( dFdy( position.xyz ) )
		);
		float pixScale = 1.0 / ( ALPHA_HASH_SCALE * maxDeriv );
		vec2 pixScales = vec2(
			exp2( floor( log2( pixScale ) ) ),
			exp2( ceil( log2( pixScale ) ) )
		);
		vec2 alpha = vec2(
			hash3D( floor( pixScales.x * position.xyz ) ),
			hash3D( floor( pixScales.y * position.xyz ) )
		);
		float lerpFactor = fract( log2( pixScale ) );
		float x = ( 1.0 - lerpFactor ) * alpha.x + lerpFactor * alpha.y;
		float a = min( lerpFactor, 1.0 - lerpFactor );
		vec3 cases = vec3(
			x * x / ( 2.0 * a * ( 1.0 - a ) ),
			( x - 0.5 * a ) / ( 1.0 - a ),
			1.0 - ( ( 1.0 - x ) * ( 1.0 - x ) / ( 2.0 * a * ( 1.0 - a ) ) )
		);
		float threshold = ( x < ( 1.0 - a ) )
			? ( ( x < a ) ? cases.x : cases.y )
			: cases.z;
		return clamp( threshold , 1.0e-6, 1.0 );
	}
#endif`,LM=`#ifdef USE_ALPHAMAP
	diffuseColor.a *= texture2D( alphaMap, vAlphaMapUv ).g;
#endif`,DM=`#ifdef USE_ALPHAMAP
	uniform sampler2D alphaMap;
#endif`,IM=`#ifdef USE_ALPHATEST
	#ifdef ALPHA_TO_COVERAGE
	diffuseColor.a = smoothstep( alphaTest, alphaTest + fwidth( diffuseColor.a ), diffuseColor.a );
	if ( diffuseColor.a == 0.0 ) discard;
	#else
	if ( diffuseColor.a < alphaTest ) discard;
	#endif
#endif`,NM=`#ifdef USE_ALPHATEST
	uniform float alphaTest;
#endif`,UM=`#ifdef USE_AOMAP
	float ambientOcclusion = ( texture2D( aoMap, vAoMapUv ).r - 1.0 ) * aoMapIntensity + 1.0;
	reflectedLight.indirectDiffuse *= ambientOcclusion;
	#if defined( USE_CLEARCOAT ) 
		clearcoatSpecularIndirect *= ambientOcclusion;
	#endif
	#if defined( USE_SHEEN ) 
		sheenSpecularIndirect *= ambientOcclusion;
	#endif
	#if defined( USE_ENVMAP ) && defined( STANDARD )
		float dotNV = saturate( dot( geometryNormal, geometryViewDir ) );
		reflectedLight.indirectSpecular *= computeSpecularOcclusion( dotNV, ambientOcclusion, material.roughness );
	#endif
#endif`,FM=`#ifdef USE_AOMAP
	uniform sampler2D aoMap;
	uniform float aoMapIntensity;
#endif`,OM=`#ifdef USE_BATCHING
	#if ! defined( GL_ANGLE_multi_draw )
	#define gl_DrawID _gl_DrawID
	uniform int _gl_DrawID;
	#endif
	uniform highp sampler2D batchingTexture;
	uniform highp usampler2D batchingIdTexture;
	mat4 getBatchingMatrix( const in float i ) {
		int size = textureSize( batchingTexture, 0 ).x;
		int j = int( i ) * 4;
		int x = j % size;
		int y = j / size;
		vec4 v1 = texelFetch( batchingTexture, ivec2( x, y ), 0 );
		vec4 v2 = texelFetch( batchingTexture, ivec2( x + 1, y ), 0 );
		vec4 v3 = texelFetch( batchingTexture, ivec2( x + 2, y ), 0 );
		vec4 v4 = texelFetch( batchingTexture, ivec2( x + 3, y ), 0 );
		return mat4( v1, v2, v3, v4 );
	}
	float getIndirectIndex( const in int i ) {
		int size = textureSize( batchingIdTexture, 0 ).x;
		int x = i % size;
		int y = i / size;
		return float( texelFetch( batchingIdTexture, ivec2( x, y ), 0 ).r );
	}
#endif
#ifdef USE_BATCHING_COLOR
	uniform sampler2D batchingColorTexture;
	vec4 getBatchingColor( const in float i ) {
		int size = textureSize( batchingColorTexture, 0 ).x;
		int j = int( i );
		int x = j % size;
		int y = j / size;
		return texelFetch( batchingColorTexture, ivec2( x, y ), 0 );
	}
#endif`,kM=`#ifdef USE_BATCHING
	mat4 batchingMatrix = getBatchingMatrix( getIndirectIndex( gl_DrawID ) );
#endif`,BM=`vec3 transformed = vec3( position );
#ifdef USE_ALPHAHASH
	vPosition = vec3( position );
#endif`,zM=`vec3 objectNormal = vec3( normal );
#ifdef USE_TANGENT
	vec3 objectTangent = vec3( tangent.xyz );
#endif`,HM=`float G_BlinnPhong_Implicit( ) {
	return 0.25;
}
float D_BlinnPhong( const in float shininess, const in float dotNH ) {
	return RECIPROCAL_PI * ( shininess * 0.5 + 1.0 ) * pow( dotNH, shininess );
}
vec3 BRDF_BlinnPhong( const in vec3 lightDir, const in vec3 viewDir, const in vec3 normal, const in vec3 specularColor, const in float shininess ) {
	vec3 halfDir = normalize( lightDir + viewDir );
	float dotNH = saturate( dot( normal, halfDir ) );
	float dotVH = saturate( dot( viewDir, halfDir ) );
	vec3 F = F_Schlick( specularColor, 1.0, dotVH );
	float G = G_BlinnPhong_Implicit( );
	float D = D_BlinnPhong( shininess, dotNH );
	return F * ( G * D );
} // validated`,GM=`#ifdef USE_IRIDESCENCE
	const mat3 XYZ_TO_REC709 = mat3(
		 3.2404542, -0.9692660,  0.0556434,
		-1.5371385,  1.8760108, -0.2040259,
		-0.4985314,  0.0415560,  1.0572252
	);
	vec3 Fresnel0ToIor( vec3 fresnel0 ) {
		vec3 sqrtF0 = sqrt( fresnel0 );
		return ( vec3( 1.0 ) + sqrtF0 ) / ( vec3( 1.0 ) - sqrtF0 );
	}
	vec3 IorToFresnel0( vec3 transmittedIor, float incidentIor ) {
		return pow2( ( transmittedIor - vec3( incidentIor ) ) / ( transmittedIor + vec3( incidentIor ) ) );
	}
	float IorToFresnel0( float transmittedIor, float incidentIor ) {
		return pow2( ( transmittedIor - incidentIor ) / ( transmittedIor + incidentIor ));
	}
	vec3 evalSensitivity( float OPD, vec3 shift ) {
		float phase = 2.0 * PI * OPD * 1.0e-9;
		vec3 val = vec3( 5.4856e-13, 4.4201e-13, 5.2481e-13 );
		vec3 pos = vec3( 1.6810e+06, 1.7953e+06, 2.2084e+06 );
		vec3 var = vec3( 4.3278e+09, 9.3046e+09, 6.6121e+09 );
		vec3 xyz = val * sqrt( 2.0 * PI * var ) * cos( pos * phase + shift ) * exp( - pow2( phase ) * var );
		xyz.x += 9.7470e-14 * sqrt( 2.0 * PI * 4.5282e+09 ) * cos( 2.2399e+06 * phase + shift[ 0 ] ) * exp( - 4.5282e+09 * pow2( phase ) );
		xyz /= 1.0685e-7;
		vec3 rgb = XYZ_TO_REC709 * xyz;
		return rgb;
	}
	vec3 evalIridescence( float outsideIOR, float eta2, float cosTheta1, float thinFilmThickness, vec3 baseF0 ) {
		vec3 I;
		float iridescenceIOR = mix( outsideIOR, eta2, smoothstep( 0.0, 0.03, thinFilmThickness ) );
		float sinTheta2Sq = pow2( outsideIOR / iridescenceIOR ) * ( 1.0 - pow2( cosTheta1 ) );
		float cosTheta2Sq = 1.0 - sinTheta2Sq;
		if ( cosTheta2Sq < 0.0 ) {
			return vec3( 1.0 );
		}
		float cosTheta2 = sqrt( cosTheta2Sq );
		float R0 = IorToFresnel0( iridescenceIOR, outsideIOR );
		float R12 = F_Schlick( R0, 1.0, cosTheta1 );
		float T121 = 1.0 - R12;
		float phi12 = 0.0;
		if ( iridescenceIOR < outsideIOR ) phi12 = PI;
		float phi21 = PI - phi12;
		vec3 baseIOR = Fresnel0ToIor( clamp( baseF0, 0.0, 0.9999 ) );		vec3 R1 = IorToFresnel0( baseIOR, iridescenceIOR );
		vec3 R23 = F_Schlick( R1, 1.0, cosTheta2 );
		vec3 phi23 = vec3( 0.0 );
		if ( baseIOR[ 0 ] < iridescenceIOR ) phi23[ 0 ] = PI;
		if ( baseIOR[ 1 ] < iridescenceIOR ) phi23[ 1 ] = PI;
		if ( baseIOR[ 2 ] < iridescenceIOR ) phi23[ 2 ] = PI;
		float OPD = 2.0 * iridescenceIOR * thinFilmThickness * cosTheta2;
		vec3 phi = vec3( phi21 ) + phi23;
		vec3 R123 = clamp( R12 * R23, 1e-5, 0.9999 );
		vec3 r123 = sqrt( R123 );
		vec3 Rs = pow2( T121 ) * R23 / ( vec3( 1.0 ) - R123 );
		vec3 C0 = R12 + Rs;
		I = C0;
		vec3 Cm = Rs - T121;
		for ( int m = 1; m <= 2; ++ m ) {
			Cm *= r123;
			vec3 Sm = 2.0 * evalSensitivity( float( m ) * OPD, float( m ) * phi );
			I += Cm * Sm;
		}
		return max( I, vec3( 0.0 ) );
	}
#endif`,VM=`#ifdef USE_BUMPMAP
	uniform sampler2D bumpMap;
	uniform float bumpScale;
	vec2 dHdxy_fwd() {
		vec2 dSTdx = dFdx( vBumpMapUv );
		vec2 dSTdy = dFdy( vBumpMapUv );
		float Hll = bumpScale * texture2D( bumpMap, vBumpMapUv ).x;
		float dBx = bumpScale * texture2D( bumpMap, vBumpMapUv + dSTdx ).x - Hll;
		float dBy = bumpScale * texture2D( bumpMap, vBumpMapUv + dSTdy ).x - Hll;
		return vec2( dBx, dBy );
	}
	vec3 perturbNormalArb( vec3 surf_pos, vec3 surf_norm, vec2 dHdxy, float faceDirection ) {
		vec3 vSigmaX = normalize( dFdx( surf_pos.xyz ) );
		vec3 vSigmaY = normalize( dFdy( surf_pos.xyz ) );
		vec3 vN = surf_norm;
		vec3 R1 = cross( vSigmaY, vN );
		vec3 R2 = cross( vN, vSigmaX );
		float fDet = dot( vSigmaX, R1 ) * faceDirection;
		vec3 vGrad = sign( fDet ) * ( dHdxy.x * R1 + dHdxy.y * R2 );
		return normalize( abs( fDet ) * surf_norm - vGrad );
	}
#endif`,WM=`#if NUM_CLIPPING_PLANES > 0
	vec4 plane;
	#ifdef ALPHA_TO_COVERAGE
		float distanceToPlane, distanceGradient;
		float clipOpacity = 1.0;
		#pragma unroll_loop_start
		for ( int i = 0; i < UNION_CLIPPING_PLANES; i ++ ) {
			plane = clippingPlanes[ i ];
			distanceToPlane = - dot( vClipPosition, plane.xyz ) + plane.w;
			distanceGradient = fwidth( distanceToPlane ) / 2.0;
			clipOpacity *= smoothstep( - distanceGradient, distanceGradient, distanceToPlane );
			if ( clipOpacity == 0.0 ) discard;
		}
		#pragma unroll_loop_end
		#if UNION_CLIPPING_PLANES < NUM_CLIPPING_PLANES
			float unionClipOpacity = 1.0;
			#pragma unroll_loop_start
			for ( int i = UNION_CLIPPING_PLANES; i < NUM_CLIPPING_PLANES; i ++ ) {
				plane = clippingPlanes[ i ];
				distanceToPlane = - dot( vClipPosition, plane.xyz ) + plane.w;
				distanceGradient = fwidth( distanceToPlane ) / 2.0;
				unionClipOpacity *= 1.0 - smoothstep( - distanceGradient, distanceGradient, distanceToPlane );
			}
			#pragma unroll_loop_end
			clipOpacity *= 1.0 - unionClipOpacity;
		#endif
		diffuseColor.a *= clipOpacity;
		if ( diffuseColor.a == 0.0 ) discard;
	#else
		#pragma unroll_loop_start
		for ( int i = 0; i < UNION_CLIPPING_PLANES; i ++ ) {
			plane = clippingPlanes[ i ];
			if ( dot( vClipPosition, plane.xyz ) > plane.w ) discard;
		}
		#pragma unroll_loop_end
		#if UNION_CLIPPING_PLANES < NUM_CLIPPING_PLANES
			bool clipped = true;
			#pragma unroll_loop_start
			for ( int i = UNION_CLIPPING_PLANES; i < NUM_CLIPPING_PLANES; i ++ ) {
				plane = clippingPlanes[ i ];
				clipped = ( dot( vClipPosition, plane.xyz ) > plane.w ) && clipped;
			}
			#pragma unroll_loop_end
			if ( clipped ) discard;
		#endif
	#endif
#endif`,XM=`#if NUM_CLIPPING_PLANES > 0
	varying vec3 vClipPosition;
	uniform vec4 clippingPlanes[ NUM_CLIPPING_PLANES ];
#endif`,qM=`#if NUM_CLIPPING_PLANES > 0
	varying vec3 vClipPosition;
#endif`,YM=`#if NUM_CLIPPING_PLANES > 0
	vClipPosition = - mvPosition.xyz;
#endif`,$M=`#if defined( USE_COLOR ) || defined( USE_COLOR_ALPHA )
	diffuseColor *= vColor;
#endif`,KM=`#if defined( USE_COLOR ) || defined( USE_COLOR_ALPHA )
	varying vec4 vColor;
#endif`,ZM=`#if defined( USE_COLOR ) || defined( USE_COLOR_ALPHA ) || defined( USE_INSTANCING_COLOR ) || defined( USE_BATCHING_COLOR )
	varying vec4 vColor;
#endif`,jM=`#if defined( USE_COLOR ) || defined( USE_COLOR_ALPHA ) || defined( USE_INSTANCING_COLOR ) || defined( USE_BATCHING_COLOR )
	vColor = vec4( 1.0 );
#endif
#ifdef USE_COLOR_ALPHA
	vColor *= color;
#elif defined( USE_COLOR )
	vColor.rgb *= color;
#endif
#ifdef USE_INSTANCING_COLOR
	vColor.rgb *= instanceColor.rgb;
#endif
#ifdef USE_BATCHING_COLOR
	vColor *= getBatchingColor( getIndirectIndex( gl_DrawID ) );
#endif`,JM=`#define PI 3.141592653589793
#define PI2 6.283185307179586
#define PI_HALF 1.5707963267948966
#define RECIPROCAL_PI 0.3183098861837907
#define RECIPROCAL_PI2 0.15915494309189535
#define EPSILON 1e-6
#ifndef saturate
#define saturate( a ) clamp( a, 0.0, 1.0 )
#endif
#define whiteComplement( a ) ( 1.0 - saturate( a ) )
float pow2( const in float x ) { return x*x; }
vec3 pow2( const in vec3 x ) { return x*x; }
float pow3( const in float x ) { return x*x*x; }
float pow4( const in float x ) { float x2 = x*x; return x2*x2; }
float max3( const in vec3 v ) { return max( max( v.x, v.y ), v.z ); }
float average( const in vec3 v ) { return dot( v, vec3( 0.3333333 ) ); }
highp float rand( const in vec2 uv ) {
	const highp float a = 12.9898, b = 78.233, c = 43758.5453;
	highp float dt = dot( uv.xy, vec2( a,b ) ), sn = mod( dt, PI );
	return fract( sin( sn ) * c );
}
#ifdef HIGH_PRECISION
	float precisionSafeLength( vec3 v ) { return length( v ); }
#else
	float precisionSafeLength( vec3 v ) {
		float maxComponent = max3( abs( v ) );
		return length( v / maxComponent ) * maxComponent;
	}
#endif
struct IncidentLight {
	vec3 color;
	vec3 direction;
	bool visible;
};
struct ReflectedLight {
	vec3 directDiffuse;
	vec3 directSpecular;
	vec3 indirectDiffuse;
	vec3 indirectSpecular;
};
#ifdef USE_ALPHAHASH
	varying vec3 vPosition;
#endif
vec3 transformDirection( in vec3 dir, in mat4 matrix ) {
	return normalize( ( matrix * vec4( dir, 0.0 ) ).xyz );
}
#define inverseTransformDirection transformDirectionByInverseViewMatrix
vec3 transformNormalByInverseViewMatrix( in vec3 normal, in mat4 viewMatrix ) {
	return normalize( ( vec4( normal, 0.0 ) * viewMatrix ).xyz );
}
vec3 transformDirectionByInverseViewMatrix( in vec3 dir, in mat4 viewMatrix ) {
	return normalize( ( vec4( dir, 0.0 ) * viewMatrix ).xyz );
}
bool isPerspectiveMatrix( mat4 m ) {
	return m[ 2 ][ 3 ] == - 1.0;
}
vec2 equirectUv( in vec3 dir ) {
	float u = atan( dir.z, dir.x ) * RECIPROCAL_PI2 + 0.5;
	float v = asin( clamp( dir.y, - 1.0, 1.0 ) ) * RECIPROCAL_PI + 0.5;
	return vec2( u, v );
}
vec3 BRDF_Lambert( const in vec3 diffuseColor ) {
	return RECIPROCAL_PI * diffuseColor;
}
vec3 F_Schlick( const in vec3 f0, const in float f90, const in float dotVH ) {
	float fresnel = exp2( ( - 5.55473 * dotVH - 6.98316 ) * dotVH );
	return f0 * ( 1.0 - fresnel ) + ( f90 * fresnel );
}
float F_Schlick( const in float f0, const in float f90, const in float dotVH ) {
	float fresnel = exp2( ( - 5.55473 * dotVH - 6.98316 ) * dotVH );
	return f0 * ( 1.0 - fresnel ) + ( f90 * fresnel );
} // validated`,QM=`vec3 transformedNormal = objectNormal;
#ifdef USE_TANGENT
	vec3 transformedTangent = objectTangent;
#endif
#ifdef USE_BATCHING
	mat3 bm = mat3( batchingMatrix );
	transformedNormal /= vec3( dot( bm[ 0 ], bm[ 0 ] ), dot( bm[ 1 ], bm[ 1 ] ), dot( bm[ 2 ], bm[ 2 ] ) );
	transformedNormal = bm * transformedNormal;
	#ifdef USE_TANGENT
		transformedTangent = bm * transformedTangent;
	#endif
#endif
#ifdef USE_INSTANCING
	mat3 im = mat3( instanceMatrix );
	transformedNormal /= vec3( dot( im[ 0 ], im[ 0 ] ), dot( im[ 1 ], im[ 1 ] ), dot( im[ 2 ], im[ 2 ] ) );
	transformedNormal = im * transformedNormal;
	#ifdef USE_TANGENT
		transformedTangent = im * transformedTangent;
	#endif
#endif
transformedNormal = normalMatrix * transformedNormal;
#ifdef FLIP_SIDED
	transformedNormal = - transformedNormal;
#endif
#ifdef USE_TANGENT
	transformedTangent = ( modelViewMatrix * vec4( transformedTangent, 0.0 ) ).xyz;
#endif`,eb=`#ifdef USE_DISPLACEMENTMAP
	uniform sampler2D displacementMap;
	uniform float displacementScale;
	uniform float displacementBias;
#endif`,tb=`#ifdef USE_DISPLACEMENTMAP
	transformed += normalize( objectNormal ) * ( texture2D( displacementMap, vDisplacementMapUv ).x * displacementScale + displacementBias );
#endif`,nb=`#ifdef USE_EMISSIVEMAP
	vec4 emissiveColor = texture2D( emissiveMap, vEmissiveMapUv );
	#ifdef DECODE_VIDEO_TEXTURE_EMISSIVE
		emissiveColor = sRGBTransferEOTF( emissiveColor );
	#endif
	totalEmissiveRadiance *= emissiveColor.rgb;
#endif`,ib=`#ifdef USE_EMISSIVEMAP
	uniform sampler2D emissiveMap;
#endif`,rb="gl_FragColor = linearToOutputTexel( gl_FragColor );",sb=`vec4 LinearTransferOETF( in vec4 value ) {
	return value;
}
vec4 sRGBTransferEOTF( in vec4 value ) {
	return vec4( mix( pow( value.rgb * 0.9478672986 + vec3( 0.0521327014 ), vec3( 2.4 ) ), value.rgb * 0.0773993808, vec3( lessThanEqual( value.rgb, vec3( 0.04045 ) ) ) ), value.a );
}
vec4 sRGBTransferOETF( in vec4 value ) {
	return vec4( mix( pow( value.rgb, vec3( 0.41666 ) ) * 1.055 - vec3( 0.055 ), value.rgb * 12.92, vec3( lessThanEqual( value.rgb, vec3( 0.0031308 ) ) ) ), value.a );
}`,ob=`#ifdef USE_ENVMAP
	#ifdef ENV_WORLDPOS
		vec3 cameraToFrag;
		if ( isOrthographic ) {
			cameraToFrag = normalize( vec3( - viewMatrix[ 0 ][ 2 ], - viewMatrix[ 1 ][ 2 ], - viewMatrix[ 2 ][ 2 ] ) );
		} else {
			cameraToFrag = normalize( vWorldPosition - cameraPosition );
		}
		vec3 worldNormal = transformNormalByInverseViewMatrix( normal, viewMatrix );
		#ifdef ENVMAP_MODE_REFLECTION
			vec3 reflectVec = reflect( cameraToFrag, worldNormal );
		#else
			vec3 reflectVec = refract( cameraToFrag, worldNormal, refractionRatio );
		#endif
	#else
		vec3 reflectVec = vReflect;
	#endif
	#ifdef ENVMAP_TYPE_CUBE
		vec4 envColor = textureCube( envMap, envMapRotation * reflectVec );
		#ifdef ENVMAP_BLENDING_MULTIPLY
			outgoingLight = mix( outgoingLight, outgoingLight * envColor.xyz, specularStrength * reflectivity );
		#elif defined( ENVMAP_BLENDING_MIX )
			outgoingLight = mix( outgoingLight, envColor.xyz, specularStrength * reflectivity );
		#elif defined( ENVMAP_BLENDING_ADD )
			outgoingLight += envColor.xyz * specularStrength * reflectivity;
		#endif
	#endif
#endif`,ab=`#ifdef USE_ENVMAP
	uniform float envMapIntensity;
	uniform mat3 envMapRotation;
	uniform samplerCube envMap;
	#ifdef ENVMAP_TYPE_PMREM
		float roughnessToMip( const in float roughness ) {
			float r = clamp( roughness, 0.0, 1.0 );
			return ENVMAP_MAX_LOD * r * ( 2.0 - r );
		}
	#endif
#endif`,lb=`#ifdef USE_ENVMAP
	uniform float reflectivity;
	#if defined( USE_BUMPMAP ) || defined( USE_NORMALMAP ) || defined( PHONG ) || defined( LAMBERT )
		#define ENV_WORLDPOS
	#endif
	#ifdef ENV_WORLDPOS
		varying vec3 vWorldPosition;
		uniform float refractionRatio;
	#else
		varying vec3 vReflect;
	#endif
#endif`,cb=`#ifdef USE_ENVMAP
	#if defined( USE_BUMPMAP ) || defined( USE_NORMALMAP ) || defined( PHONG ) || defined( LAMBERT )
		#define ENV_WORLDPOS
	#endif
	#ifdef ENV_WORLDPOS
		
		varying vec3 vWorldPosition;
	#else
		varying vec3 vReflect;
		uniform float refractionRatio;
	#endif
#endif`,ub=`#ifdef USE_ENVMAP
	#ifdef ENV_WORLDPOS
		vWorldPosition = worldPosition.xyz;
	#else
		vec3 cameraToVertex;
		if ( isOrthographic ) {
			cameraToVertex = normalize( vec3( - viewMatrix[ 0 ][ 2 ], - viewMatrix[ 1 ][ 2 ], - viewMatrix[ 2 ][ 2 ] ) );
		} else {
			cameraToVertex = normalize( worldPosition.xyz - cameraPosition );
		}
		vec3 worldNormal = transformNormalByInverseViewMatrix( transformedNormal, viewMatrix );
		#ifdef ENVMAP_MODE_REFLECTION
			vReflect = reflect( cameraToVertex, worldNormal );
		#else
			vReflect = refract( cameraToVertex, worldNormal, refractionRatio );
		#endif
	#endif
#endif`,hb=`#ifdef USE_FOG
	vFogDepth = - mvPosition.z;
#endif`,fb=`#ifdef USE_FOG
	varying float vFogDepth;
#endif`,db=`#ifdef USE_FOG
	#ifdef FOG_EXP2
		float fogFactor = 1.0 - exp( - fogDensity * fogDensity * vFogDepth * vFogDepth );
	#else
		float fogFactor = smoothstep( fogNear, fogFar, vFogDepth );
	#endif
	gl_FragColor.rgb = mix( gl_FragColor.rgb, fogColor, fogFactor );
#endif`,pb=`#ifdef USE_FOG
	uniform vec3 fogColor;
	varying float vFogDepth;
	#ifdef FOG_EXP2
		uniform float fogDensity;
	#else
		uniform float fogNear;
		uniform float fogFar;
	#endif
#endif`,mb=`#ifdef USE_GRADIENTMAP
	uniform sampler2D gradientMap;
#endif
vec3 getGradientIrradiance( vec3 normal, vec3 lightDirection ) {
	float dotNL = dot( normal, lightDirection );
	vec2 coord = vec2( dotNL * 0.5 + 0.5, 0.0 );
	#ifdef USE_GRADIENTMAP
		return vec3( texture2D( gradientMap, coord ).r );
	#else
		vec2 fw = fwidth( coord ) * 0.5;
		return mix( vec3( 0.7 ), vec3( 1.0 ), smoothstep( 0.7 - fw.x, 0.7 + fw.x, coord.x ) );
	#endif
}`,gb=`#ifdef USE_LIGHTMAP
	uniform sampler2D lightMap;
	uniform float lightMapIntensity;
#endif`,_b=`LambertMaterial material;
material.diffuseColor = diffuseColor.rgb;
material.specularStrength = specularStrength;`,vb=`varying vec3 vViewPosition;
struct LambertMaterial {
	vec3 diffuseColor;
	float specularStrength;
};
void RE_Direct_Lambert( const in IncidentLight directLight, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in LambertMaterial material, inout ReflectedLight reflectedLight ) {
	float dotNL = saturate( dot( geometryNormal, directLight.direction ) );
	vec3 irradiance = dotNL * directLight.color;
	reflectedLight.directDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );
}
void RE_IndirectDiffuse_Lambert( const in vec3 irradiance, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in LambertMaterial material, inout ReflectedLight reflectedLight ) {
	reflectedLight.indirectDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );
}
#define RE_Direct				RE_Direct_Lambert
#define RE_IndirectDiffuse		RE_IndirectDiffuse_Lambert`,xb=`uniform bool receiveShadow;
uniform vec3 ambientLightColor;
#if defined( USE_LIGHT_PROBES )
	uniform vec3 lightProbe[ 9 ];
#endif
vec3 shGetIrradianceAt( in vec3 normal, in vec3 shCoefficients[ 9 ] ) {
	float x = normal.x, y = normal.y, z = normal.z;
	vec3 result = shCoefficients[ 0 ] * 0.886227;
	result += shCoefficients[ 1 ] * 2.0 * 0.511664 * y;
	result += shCoefficients[ 2 ] * 2.0 * 0.511664 * z;
	result += shCoefficients[ 3 ] * 2.0 * 0.511664 * x;
	result += shCoefficients[ 4 ] * 2.0 * 0.429043 * x * y;
	result += shCoefficients[ 5 ] * 2.0 * 0.429043 * y * z;
	result += shCoefficients[ 6 ] * ( 0.743125 * z * z - 0.247708 );
	result += shCoefficients[ 7 ] * 2.0 * 0.429043 * x * z;
	result += shCoefficients[ 8 ] * 0.429043 * ( x * x - y * y );
	return result;
}
vec3 getLightProbeIrradiance( const in vec3 lightProbe[ 9 ], const in vec3 normal ) {
	vec3 worldNormal = transformNormalByInverseViewMatrix( normal, viewMatrix );
	vec3 irradiance = shGetIrradianceAt( worldNormal, lightProbe );
	return irradiance;
}
vec3 getAmbientLightIrradiance( const in vec3 ambientLightColor ) {
	vec3 irradiance = ambientLightColor;
	return irradiance;
}
float getDistanceAttenuation( const in float lightDistance, const in float cutoffDistance, const in float decayExponent ) {
	float distanceFalloff = 1.0 / max( pow( lightDistance, decayExponent ), 0.01 );
	if ( cutoffDistance > 0.0 ) {
		distanceFalloff *= pow2( saturate( 1.0 - pow4( lightDistance / cutoffDistance ) ) );
	}
	return distanceFalloff;
}
float getSpotAttenuation( const in float coneCosine, const in float penumbraCosine, const in float angleCosine ) {
	return smoothstep( coneCosine, penumbraCosine, angleCosine );
}
#if NUM_SUN_LIGHTS > 0
	struct SunLight {
		vec3 direction;
		vec3 color;
	};
	uniform SunLight sunLights[ NUM_SUN_LIGHTS ];
	void getSunLightInfo( const in SunLight sunLight, out IncidentLight light ) {
		light.color = sunLight.color;
		light.direction = sunLight.direction;
		light.visible = true;
	}
#endif
#if NUM_DIR_LIGHTS > 0
	struct DirectionalLight {
		vec3 direction;
		vec3 color;
	};
	uniform DirectionalLight directionalLights[ NUM_DIR_LIGHTS ];
	void getDirectionalLightInfo( const in DirectionalLight directionalLight, out IncidentLight light ) {
		light.color = directionalLight.color;
		light.direction = directionalLight.direction;
		light.visible = true;
	}
#endif
#if NUM_POINT_LIGHTS > 0
	struct PointLight {
		vec3 position;
		vec3 color;
		float distance;
		float decay;
	};
	uniform PointLight pointLights[ NUM_POINT_LIGHTS ];
	void getPointLightInfo( const in PointLight pointLight, const in vec3 geometryPosition, out IncidentLight light ) {
		vec3 lVector = pointLight.position - geometryPosition;
		light.direction = normalize( lVector );
		float lightDistance = length( lVector );
		light.color = pointLight.color;
		light.color *= getDistanceAttenuation( lightDistance, pointLight.distance, pointLight.decay );
		light.visible = ( light.color != vec3( 0.0 ) );
	}
#endif
#if NUM_SPOT_LIGHTS > 0
	struct SpotLight {
		vec3 position;
		vec3 direction;
		vec3 color;
		float distance;
		float decay;
		float coneCos;
		float penumbraCos;
	};
	uniform SpotLight spotLights[ NUM_SPOT_LIGHTS ];
	void getSpotLightInfo( const in SpotLight spotLight, const in vec3 geometryPosition, out IncidentLight light ) {
		vec3 lVector = spotLight.position - geometryPosition;
		light.direction = normalize( lVector );
		float angleCos = dot( light.direction, spotLight.direction );
		float spotAttenuation = getSpotAttenuation( spotLight.coneCos, spotLight.penumbraCos, angleCos );
		if ( spotAttenuation > 0.0 ) {
			float lightDistance = length( lVector );
			light.color = spotLight.color * spotAttenuation;
			light.color *= getDistanceAttenuation( lightDistance, spotLight.distance, spotLight.decay );
			light.visible = ( light.color != vec3( 0.0 ) );
		} else {
			light.color = vec3( 0.0 );
			light.visible = false;
		}
	}
#endif
#if NUM_RECT_AREA_LIGHTS > 0
	struct RectAreaLight {
		vec3 color;
		vec3 position;
		vec3 halfWidth;
		vec3 halfHeight;
	};
	uniform sampler2D ltc_1;	uniform sampler2D ltc_2;
	uniform RectAreaLight rectAreaLights[ NUM_RECT_AREA_LIGHTS ];
#endif
#if NUM_HEMI_LIGHTS > 0
	struct HemisphereLight {
		vec3 direction;
		vec3 skyColor;
		vec3 groundColor;
	};
	uniform HemisphereLight hemisphereLights[ NUM_HEMI_LIGHTS ];
	vec3 getHemisphereLightIrradiance( const in HemisphereLight hemiLight, const in vec3 normal ) {
		float dotNL = dot( normal, hemiLight.direction );
		float hemiDiffuseWeight = 0.5 * dotNL + 0.5;
		vec3 irradiance = mix( hemiLight.groundColor, hemiLight.skyColor, hemiDiffuseWeight );
		return irradiance;
	}
#endif
#include <lightprobes_pars_fragment>`,yb=`#ifdef USE_ENVMAP
	vec3 getIBLIrradiance( const in vec3 normal ) {
		#ifdef ENVMAP_TYPE_PMREM
			vec3 worldNormal = transformNormalByInverseViewMatrix( normal, viewMatrix );
			vec4 envMapColor = textureLod( envMap, envMapRotation * worldNormal, ENVMAP_MAX_LOD );
			return PI * envMapColor.rgb * envMapIntensity;
		#else
			return vec3( 0.0 );
		#endif
	}
	vec3 getIBLRadiance( const in vec3 viewDir, const in vec3 normal, const in float roughness ) {
		#ifdef ENVMAP_TYPE_PMREM
			vec3 reflectVec = reflect( - viewDir, normal );
			reflectVec = normalize( mix( reflectVec, normal, pow4( roughness ) ) );
			reflectVec = transformDirectionByInverseViewMatrix( reflectVec, viewMatrix );
			vec4 envMapColor = textureLod( envMap, envMapRotation * reflectVec, roughnessToMip( roughness ) );
			return envMapColor.rgb * envMapIntensity;
		#else
			return vec3( 0.0 );
		#endif
	}
	#ifdef USE_RETROREFLECTION
		vec3 getIBLRetroRadiance( const in vec3 viewDir, const in vec3 normal, const in float roughness ) {
			#ifdef ENVMAP_TYPE_PMREM
				vec3 retroVec = normalize( mix( viewDir, normal, pow4( roughness ) ) );
				retroVec = transformDirectionByInverseViewMatrix( retroVec, viewMatrix );
				vec4 envMapColor = textureLod( envMap, envMapRotation * retroVec, roughnessToMip( roughness ) );
				return envMapColor.rgb * envMapIntensity;
			#else
				return vec3( 0.0 );
			#endif
		}
	#endif
	#ifdef USE_ANISOTROPY
		vec3 getIBLAnisotropyRadiance( const in vec3 viewDir, const in vec3 normal, const in float roughness, const in vec3 bitangent, const in float anisotropy ) {
			#ifdef ENVMAP_TYPE_PMREM
				vec3 bentNormal = cross( bitangent, viewDir );
				bentNormal = normalize( cross( bentNormal, bitangent ) );
				bentNormal = normalize( mix( bentNormal, normal, pow2( pow2( 1.0 - anisotropy * ( 1.0 - roughness ) ) ) ) );
				return getIBLRadiance( viewDir, bentNormal, roughness );
			#else
				return vec3( 0.0 );
			#endif
		}
		#ifdef USE_RETROREFLECTION
			vec3 getIBLAnisotropyRetroRadiance( const in vec3 viewDir, const in vec3 normal, const in float roughness, const in vec3 bitangent, const in float anisotropy ) {
				#ifdef ENVMAP_TYPE_PMREM
					vec3 bentNormal = cross( bitangent, viewDir );
					bentNormal = normalize( cross( bentNormal, bitangent ) );
					bentNormal = normalize( mix( bentNormal, normal, pow2( pow2( 1.0 - anisotropy * ( 1.0 - roughness ) ) ) ) );
					return getIBLRetroRadiance( viewDir, bentNormal, roughness );
				#else
					return vec3( 0.0 );
				#endif
			}
		#endif
	#endif
#endif`,Sb=`ToonMaterial material;
material.diffuseColor = diffuseColor.rgb;`,Mb=`varying vec3 vViewPosition;
struct ToonMaterial {
	vec3 diffuseColor;
};
void RE_Direct_Toon( const in IncidentLight directLight, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in ToonMaterial material, inout ReflectedLight reflectedLight ) {
	vec3 irradiance = getGradientIrradiance( geometryNormal, directLight.direction ) * directLight.color;
	reflectedLight.directDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );
}
void RE_IndirectDiffuse_Toon( const in vec3 irradiance, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in ToonMaterial material, inout ReflectedLight reflectedLight ) {
	reflectedLight.indirectDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );
}
#define RE_Direct				RE_Direct_Toon
#define RE_IndirectDiffuse		RE_IndirectDiffuse_Toon`,bb=`BlinnPhongMaterial material;
material.diffuseColor = diffuseColor.rgb;
material.specularColor = specular;
material.specularShininess = shininess;
material.specularStrength = specularStrength;`,Eb=`varying vec3 vViewPosition;
struct BlinnPhongMaterial {
	vec3 diffuseColor;
	vec3 specularColor;
	float specularShininess;
	float specularStrength;
};
void RE_Direct_BlinnPhong( const in IncidentLight directLight, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in BlinnPhongMaterial material, inout ReflectedLight reflectedLight ) {
	float dotNL = saturate( dot( geometryNormal, directLight.direction ) );
	vec3 irradiance = dotNL * directLight.color;
	reflectedLight.directDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );
	reflectedLight.directSpecular += irradiance * BRDF_BlinnPhong( directLight.direction, geometryViewDir, geometryNormal, material.specularColor, material.specularShininess ) * material.specularStrength;
}
void RE_IndirectDiffuse_BlinnPhong( const in vec3 irradiance, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in BlinnPhongMaterial material, inout ReflectedLight reflectedLight ) {
	reflectedLight.indirectDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );
}
#define RE_Direct				RE_Direct_BlinnPhong
#define RE_IndirectDiffuse		RE_IndirectDiffuse_BlinnPhong`,wb=`PhysicalMaterial material;
material.diffuseColor = diffuseColor.rgb;
material.diffuseContribution = diffuseColor.rgb * ( 1.0 - metalnessFactor );
material.metalness = metalnessFactor;
vec3 dxy = max( abs( dFdx( nonPerturbedNormal ) ), abs( dFdy( nonPerturbedNormal ) ) );
float geometryRoughness = max( max( dxy.x, dxy.y ), dxy.z );
material.roughness = max( roughnessFactor, 0.045 );
material.roughness += geometryRoughness;
material.roughness = min( material.roughness, 1.0 );
#ifdef USE_DIFFUSE_ROUGHNESS
	float diffuseRoughnessFactor = diffuseRoughness;
	#ifdef USE_DIFFUSE_ROUGHNESSMAP
		diffuseRoughnessFactor *= texture2D( diffuseRoughnessMap, vDiffuseRoughnessMapUv ).r;
	#endif
	material.diffuseRoughness = saturate( diffuseRoughnessFactor );
#endif
#ifdef IOR
	material.ior = ior;
	#ifdef USE_SPECULAR
		float specularIntensityFactor = specularIntensity;
		vec3 specularColorFactor = specularColor;
		#ifdef USE_SPECULAR_COLORMAP
			specularColorFactor *= texture2D( specularColorMap, vSpecularColorMapUv ).rgb;
		#endif
		#ifdef USE_SPECULAR_INTENSITYMAP
			specularIntensityFactor *= texture2D( specularIntensityMap, vSpecularIntensityMapUv ).a;
		#endif
		material.specularF90 = mix( specularIntensityFactor, 1.0, metalnessFactor );
	#else
		float specularIntensityFactor = 1.0;
		vec3 specularColorFactor = vec3( 1.0 );
		material.specularF90 = 1.0;
	#endif
	material.specularColor = min( pow2( ( material.ior - 1.0 ) / ( material.ior + 1.0 ) ) * specularColorFactor, vec3( 1.0 ) ) * specularIntensityFactor;
	material.specularColorBlended = mix( material.specularColor, diffuseColor.rgb, metalnessFactor );
#else
	material.specularColor = vec3( 0.04 );
	material.specularColorBlended = mix( material.specularColor, diffuseColor.rgb, metalnessFactor );
	material.specularF90 = 1.0;
#endif
#ifdef USE_CLEARCOAT
	material.clearcoat = clearcoat;
	material.clearcoatRoughness = clearcoatRoughness;
	material.clearcoatF0 = vec3( 0.04 );
	material.clearcoatF90 = 1.0;
	#ifdef USE_CLEARCOATMAP
		material.clearcoat *= texture2D( clearcoatMap, vClearcoatMapUv ).x;
	#endif
	#ifdef USE_CLEARCOAT_ROUGHNESSMAP
		material.clearcoatRoughness *= texture2D( clearcoatRoughnessMap, vClearcoatRoughnessMapUv ).y;
	#endif
	material.clearcoat = saturate( material.clearcoat );	material.clearcoatRoughness = max( material.clearcoatRoughness, 0.045 );
	material.clearcoatRoughness += geometryRoughness;
	material.clearcoatRoughness = min( material.clearcoatRoughness, 1.0 );
#endif
#ifdef USE_DISPERSION
	material.dispersion = dispersion;
#endif
#ifdef USE_RETROREFLECTION
	material.retroreflectivity = retroreflectivity;
#endif
#ifdef USE_IRIDESCENCE
	material.iridescence = iridescence;
	material.iridescenceIOR = iridescenceIOR;
	#ifdef USE_IRIDESCENCEMAP
		material.iridescence *= texture2D( iridescenceMap, vIridescenceMapUv ).r;
	#endif
	#ifdef USE_IRIDESCENCE_THICKNESSMAP
		material.iridescenceThickness = (iridescenceThicknessMaximum - iridescenceThicknessMinimum) * texture2D( iridescenceThicknessMap, vIridescenceThicknessMapUv ).g + iridescenceThicknessMinimum;
	#else
		material.iridescenceThickness = iridescenceThicknessMaximum;
	#endif
#endif
#ifdef USE_SHEEN
	material.sheenColor = sheenColor;
	#ifdef USE_SHEEN_COLORMAP
		material.sheenColor *= texture2D( sheenColorMap, vSheenColorMapUv ).rgb;
	#endif
	material.sheenRoughness = clamp( sheenRoughness, 0.0001, 1.0 );
	#ifdef USE_SHEEN_ROUGHNESSMAP
		material.sheenRoughness *= texture2D( sheenRoughnessMap, vSheenRoughnessMapUv ).a;
	#endif
#endif
#ifdef USE_ANISOTROPY
	#ifdef USE_ANISOTROPYMAP
		mat2 anisotropyMat = mat2( anisotropyVector.x, anisotropyVector.y, - anisotropyVector.y, anisotropyVector.x );
		vec3 anisotropyPolar = texture2D( anisotropyMap, vAnisotropyMapUv ).rgb;
		vec2 anisotropyV = anisotropyMat * normalize( 2.0 * anisotropyPolar.rg - vec2( 1.0 ) ) * anisotropyPolar.b;
	#else
		vec2 anisotropyV = anisotropyVector;
	#endif
	material.anisotropy = length( anisotropyV );
	if( material.anisotropy == 0.0 ) {
		anisotropyV = vec2( 1.0, 0.0 );
	} else {
		anisotropyV /= material.anisotropy;
		material.anisotropy = saturate( material.anisotropy );
	}
	material.alphaT = mix( pow2( material.roughness ), 1.0, pow2( material.anisotropy ) );
	material.anisotropyT = tbn[ 0 ] * anisotropyV.x + tbn[ 1 ] * anisotropyV.y;
	material.anisotropyB = tbn[ 1 ] * anisotropyV.x - tbn[ 0 ] * anisotropyV.y;
#endif`,Tb=`uniform sampler2D dfgLUT;
struct PhysicalMaterial {
	vec3 diffuseColor;
	vec3 diffuseContribution;
	vec3 specularColor;
	vec3 specularColorBlended;
	float roughness;
	float metalness;
	float specularF90;
	float dispersion;
	vec2 dfg;
	vec3 multiScatteringCompensation;
	#ifdef USE_DIFFUSE_ROUGHNESS
		float diffuseRoughness;
	#endif
	#ifdef USE_RETROREFLECTION
		float retroreflectivity;
	#endif
	#ifdef USE_CLEARCOAT
		float clearcoat;
		float clearcoatRoughness;
		vec3 clearcoatF0;
		float clearcoatF90;
	#endif
	#ifdef USE_IRIDESCENCE
		float iridescence;
		float iridescenceIOR;
		float iridescenceThickness;
		vec3 iridescenceFresnel;
		vec3 iridescenceF0Dielectric;
		vec3 iridescenceF0Metallic;
	#endif
	#ifdef USE_SHEEN
		vec3 sheenColor;
		float sheenRoughness;
	#endif
	#ifdef IOR
		float ior;
	#endif
	#ifdef USE_TRANSMISSION
		float transmission;
		float transmissionAlpha;
		float thickness;
		float attenuationDistance;
		vec3 attenuationColor;
	#endif
	#ifdef USE_ANISOTROPY
		float anisotropy;
		float alphaT;
		vec3 anisotropyT;
		vec3 anisotropyB;
	#endif
};
vec3 clearcoatSpecularDirect = vec3( 0.0 );
vec3 clearcoatSpecularIndirect = vec3( 0.0 );
vec3 sheenSpecularDirect = vec3( 0.0 );
vec3 sheenSpecularIndirect = vec3(0.0 );
vec3 Schlick_to_F0( const in vec3 f, const in float f90, const in float dotVH ) {
    float x = clamp( 1.0 - dotVH, 0.0, 1.0 );
    float x2 = x * x;
    float x5 = clamp( x * x2 * x2, 0.0, 0.9999 );
    return ( f - vec3( f90 ) * x5 ) / ( 1.0 - x5 );
}
#ifdef USE_DIFFUSE_ROUGHNESS
	const float EON_EPSILON = 1e-7;
	float FON_DirectionalAlbedo( const in float mu, const in float roughness, const in float A ) {
		float muComp = 1.0 - mu;
		float gOverPi = muComp * ( 0.0571085289 + muComp * ( 0.491881867 + muComp * ( - 0.332181442 + muComp * 0.0714429953 ) ) );
		return A * ( 1.0 + roughness * gOverPi );
	}
	vec3 BRDF_EON( const in vec3 lightDir, const in vec3 viewDir, const in vec3 normal, const in vec3 diffuseColor, const in float roughness ) {
		vec3 rho = saturate( diffuseColor );
		if ( roughness <= EON_EPSILON ) return BRDF_Lambert( rho );
		float dotNL = saturate( dot( normal, lightDir ) );
		float dotNV = saturate( dot( normal, viewDir ) );
		float s = dot( lightDir, viewDir ) - dotNL * dotNV;
		float sOverT = ( s > 0.0 ) ? s / max( max( dotNL, dotNV ), EON_EPSILON ) : s;
		float A = 1.0 / ( 1.0 + ( 0.5 - 2.0 / ( 3.0 * PI ) ) * roughness );
		vec3 singleScatter = rho * RECIPROCAL_PI * A * ( 1.0 + roughness * sOverT );
		float averageAlbedo = A * ( 1.0 + ( 2.0 / 3.0 - 28.0 / ( 15.0 * PI ) ) * roughness );
		float albedoV = FON_DirectionalAlbedo( dotNV, roughness, A );
		float albedoL = FON_DirectionalAlbedo( dotNL, roughness, A );
		vec3 rhoMultiScatter = rho * rho * averageAlbedo / max( vec3( EON_EPSILON ), vec3( 1.0 ) - rho * ( 1.0 - averageAlbedo ) );
		vec3 multiScatter = rhoMultiScatter * RECIPROCAL_PI
			* max( EON_EPSILON, 1.0 - albedoV )
			* max( EON_EPSILON, 1.0 - albedoL )
			/ max( EON_EPSILON, 1.0 - averageAlbedo );
		return singleScatter + multiScatter;
	}
	vec3 EON_DirectionalAlbedo( const in vec3 diffuseColor, const in float roughness, const in float dotNV ) {
		vec3 rho = saturate( diffuseColor );
		if ( roughness <= EON_EPSILON ) return rho;
		float A = 1.0 / ( 1.0 + ( 0.5 - 2.0 / ( 3.0 * PI ) ) * roughness );
		float directionalAlbedo = FON_DirectionalAlbedo( dotNV, roughness, A );
		float averageAlbedo = A * ( 1.0 + ( 2.0 / 3.0 - 28.0 / ( 15.0 * PI ) ) * roughness );
		vec3 rhoMultiScatter = rho * rho * averageAlbedo / max( vec3( EON_EPSILON ), vec3( 1.0 ) - rho * ( 1.0 - averageAlbedo ) );
		return rho * directionalAlbedo + rhoMultiScatter * ( 1.0 - directionalAlbedo );
	}
#endif
float V_GGX_SmithCorrelated( const in float alpha, const in float dotNL, const in float dotNV ) {
	float a2 = pow2( alpha );
	float gv = dotNL * sqrt( a2 + ( 1.0 - a2 ) * pow2( dotNV ) );
	float gl = dotNV * sqrt( a2 + ( 1.0 - a2 ) * pow2( dotNL ) );
	return 0.5 / max( gv + gl, EPSILON );
}
float D_GGX( const in float alpha, const in float dotNH ) {
	float a2 = pow2( alpha );
	float denom = pow2( dotNH ) * ( a2 - 1.0 ) + 1.0;
	return RECIPROCAL_PI * a2 / pow2( denom );
}
#ifdef USE_ANISOTROPY
	float V_GGX_SmithCorrelated_Anisotropic( const in float alphaT, const in float alphaB, const in float dotTV, const in float dotBV, const in float dotTL, const in float dotBL, const in float dotNV, const in float dotNL ) {
		float gv = dotNL * length( vec3( alphaT * dotTV, alphaB * dotBV, dotNV ) );
		float gl = dotNV * length( vec3( alphaT * dotTL, alphaB * dotBL, dotNL ) );
		return 0.5 / max( gv + gl, EPSILON );
	}
	float D_GGX_Anisotropic( const in float alphaT, const in float alphaB, const in float dotNH, const in float dotTH, const in float dotBH ) {
		float a2 = alphaT * alphaB;
		highp vec3 v = vec3( alphaB * dotTH, alphaT * dotBH, a2 * dotNH );
		highp float v2 = dot( v, v );
		float w2 = a2 / v2;
		return RECIPROCAL_PI * a2 * pow2 ( w2 );
	}
#endif
#ifdef USE_CLEARCOAT
	vec3 BRDF_GGX_Clearcoat( const in vec3 lightDir, const in vec3 viewDir, const in vec3 normal, const in PhysicalMaterial material) {
		vec3 f0 = material.clearcoatF0;
		float f90 = material.clearcoatF90;
		float roughness = max( material.clearcoatRoughness, 0.045 );
		float alpha = pow2( roughness );
		vec3 halfDir = normalize( lightDir + viewDir );
		float dotNL = saturate( dot( normal, lightDir ) );
		float dotNV = saturate( dot( normal, viewDir ) );
		float dotNH = saturate( dot( normal, halfDir ) );
		float dotVH = saturate( dot( viewDir, halfDir ) );
		vec3 F = F_Schlick( f0, f90, dotVH );
		float V = V_GGX_SmithCorrelated( alpha, dotNL, dotNV );
		float D = D_GGX( alpha, dotNH );
		return F * ( V * D );
	}
#endif
vec3 BRDF_GGX( const in vec3 lightDir, const in vec3 viewDir, const in vec3 normal, const in PhysicalMaterial material ) {
	vec3 f0 = material.specularColorBlended;
	float f90 = material.specularF90;
	float roughness = max( material.roughness, 0.045 );
	float alpha = pow2( roughness );
	vec3 halfDir = normalize( lightDir + viewDir );
	float dotNL = saturate( dot( normal, lightDir ) );
	float dotNV = saturate( dot( normal, viewDir ) );
	float dotNH = saturate( dot( normal, halfDir ) );
	float dotVH = saturate( dot( viewDir, halfDir ) );
	vec3 F = F_Schlick( f0, f90, dotVH );
	#ifdef USE_IRIDESCENCE
		F = mix( F, material.iridescenceFresnel, material.iridescence );
	#endif
	#ifdef USE_ANISOTROPY
		float dotTL = dot( material.anisotropyT, lightDir );
		float dotTV = dot( material.anisotropyT, viewDir );
		float dotTH = dot( material.anisotropyT, halfDir );
		float dotBL = dot( material.anisotropyB, lightDir );
		float dotBV = dot( material.anisotropyB, viewDir );
		float dotBH = dot( material.anisotropyB, halfDir );
		float alphaT = max( material.alphaT, alpha );
		float V = V_GGX_SmithCorrelated_Anisotropic( alphaT, alpha, dotTV, dotBV, dotTL, dotBL, dotNV, dotNL );
		float D = D_GGX_Anisotropic( alphaT, alpha, dotNH, dotTH, dotBH );
	#else
		float V = V_GGX_SmithCorrelated( alpha, dotNL, dotNV );
		float D = D_GGX( alpha, dotNH );
	#endif
	return F * ( V * D );
}
vec2 LTC_Uv( const in vec3 N, const in vec3 V, const in float roughness ) {
	const float LUT_SIZE = 64.0;
	const float LUT_SCALE = ( LUT_SIZE - 1.0 ) / LUT_SIZE;
	const float LUT_BIAS = 0.5 / LUT_SIZE;
	float dotNV = saturate( dot( N, V ) );
	vec2 uv = vec2( roughness, sqrt( 1.0 - dotNV ) );
	uv = uv * LUT_SCALE + LUT_BIAS;
	return uv;
}
float LTC_ClippedSphereFormFactor( const in vec3 f ) {
	float l = length( f );
	return max( ( l * l + f.z ) / ( l + 1.0 ), 0.0 );
}
vec3 LTC_EdgeVectorFormFactor( const in vec3 v1, const in vec3 v2 ) {
	float x = dot( v1, v2 );
	float y = abs( x );
	float a = 0.8543985 + ( 0.4965155 + 0.0145206 * y ) * y;
	float b = 3.4175940 + ( 4.1616724 + y ) * y;
	float v = a / b;
	float theta_sintheta = ( x > 0.0 ) ? v : 0.5 * inversesqrt( max( 1.0 - x * x, 1e-7 ) ) - v;
	return cross( v1, v2 ) * theta_sintheta;
}
vec3 LTC_Evaluate( const in vec3 N, const in vec3 V, const in vec3 P, const in mat3 mInv, const in vec3 rectCoords[ 4 ] ) {
	vec3 v1 = rectCoords[ 1 ] - rectCoords[ 0 ];
	vec3 v2 = rectCoords[ 3 ] - rectCoords[ 0 ];
	vec3 lightNormal = cross( v1, v2 );
	if( dot( lightNormal, P - rectCoords[ 0 ] ) < 0.0 ) return vec3( 0.0 );
	vec3 T1, T2;
	T1 = normalize( V - N * dot( V, N ) );
	T2 = - cross( N, T1 );
	mat3 mat = mInv * transpose( mat3( T1, T2, N ) );
	vec3 coords[ 4 ];
	coords[ 0 ] = mat * ( rectCoords[ 0 ] - P );
	coords[ 1 ] = mat * ( rectCoords[ 1 ] - P );
	coords[ 2 ] = mat * ( rectCoords[ 2 ] - P );
	coords[ 3 ] = mat * ( rectCoords[ 3 ] - P );
	coords[ 0 ] = normalize( coords[ 0 ] );
	coords[ 1 ] = normalize( coords[ 1 ] );
	coords[ 2 ] = normalize( coords[ 2 ] );
	coords[ 3 ] = normalize( coords[ 3 ] );
	vec3 vectorFormFactor = vec3( 0.0 );
	vectorFormFactor += LTC_EdgeVectorFormFactor( coords[ 0 ], coords[ 1 ] );
	vectorFormFactor += LTC_EdgeVectorFormFactor( coords[ 1 ], coords[ 2 ] );
	vectorFormFactor += LTC_EdgeVectorFormFactor( coords[ 2 ], coords[ 3 ] );
	vectorFormFactor += LTC_EdgeVectorFormFactor( coords[ 3 ], coords[ 0 ] );
	float result = LTC_ClippedSphereFormFactor( vectorFormFactor );
	return vec3( result );
}
#if defined( USE_SHEEN )
float D_Charlie( float roughness, float dotNH ) {
	float alpha = pow2( roughness );
	float invAlpha = 1.0 / alpha;
	float cos2h = dotNH * dotNH;
	float sin2h = max( 1.0 - cos2h, 0.0078125 );
	return ( 2.0 + invAlpha ) * pow( sin2h, invAlpha * 0.5 ) / ( 2.0 * PI );
}
float V_Neubelt( float dotNV, float dotNL ) {
	return saturate( 1.0 / ( 4.0 * ( dotNL + dotNV - dotNL * dotNV ) ) );
}
vec3 BRDF_Sheen( const in vec3 lightDir, const in vec3 viewDir, const in vec3 normal, vec3 sheenColor, const in float sheenRoughness ) {
	vec3 halfDir = normalize( lightDir + viewDir );
	float dotNL = saturate( dot( normal, lightDir ) );
	float dotNV = saturate( dot( normal, viewDir ) );
	float dotNH = saturate( dot( normal, halfDir ) );
	float D = D_Charlie( sheenRoughness, dotNH );
	float V = V_Neubelt( dotNV, dotNL );
	return sheenColor * ( D * V );
}
#endif
float IBLSheenBRDF( const in vec3 normal, const in vec3 viewDir, const in float roughness ) {
	float dotNV = saturate( dot( normal, viewDir ) );
	float r2 = roughness * roughness;
	float rInv = 1.0 / ( roughness + 0.1 );
	float a = -1.9362 + 1.0678 * roughness + 0.4573 * r2 - 0.8469 * rInv;
	float b = -0.6014 + 0.5538 * roughness - 0.4670 * r2 - 0.1255 * rInv;
	float DG = exp( a * dotNV + b );
	return saturate( DG );
}
vec3 EnvironmentBRDF( const in vec3 normal, const in vec3 viewDir, const in vec3 specularColor, const in float specularF90, const in float roughness ) {
	float dotNV = saturate( dot( normal, viewDir ) );
	vec2 fab = texture2D( dfgLUT, vec2( roughness, dotNV ) ).rg;
	return specularColor * fab.x + specularF90 * fab.y;
}
#ifdef USE_IRIDESCENCE
void computeMultiscatteringIridescence( const in vec2 fab, const in vec3 specularColor, const in float specularF90, const in float iridescence, const in vec3 iridescenceF0, inout vec3 singleScatter, inout vec3 multiScatter ) {
#else
void computeMultiscattering( const in vec2 fab, const in vec3 specularColor, const in float specularF90, inout vec3 singleScatter, inout vec3 multiScatter ) {
#endif
	#ifdef USE_IRIDESCENCE
		vec3 Fr = mix( specularColor, iridescenceF0, iridescence );
	#else
		vec3 Fr = specularColor;
	#endif
	vec3 FssEss = Fr * fab.x + specularF90 * fab.y;
	float Ess = fab.x + fab.y;
	float Ems = 1.0 - Ess;
	vec3 Favg = Fr + ( 1.0 - Fr ) * 0.047619;	vec3 Fms = FssEss * Favg / ( 1.0 - Ems * Favg );
	singleScatter += FssEss;
	multiScatter += Fms * Ems;
}
#if NUM_RECT_AREA_LIGHTS > 0
	void RE_Direct_RectArea_Physical( const in RectAreaLight rectAreaLight, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in PhysicalMaterial material, inout ReflectedLight reflectedLight ) {
		vec3 normal = geometryNormal;
		vec3 viewDir = geometryViewDir;
		vec3 position = geometryPosition;
		vec3 lightPos = rectAreaLight.position;
		vec3 halfWidth = rectAreaLight.halfWidth;
		vec3 halfHeight = rectAreaLight.halfHeight;
		vec3 lightColor = rectAreaLight.color;
		float roughness = material.roughness;
		vec3 rectCoords[ 4 ];
		rectCoords[ 0 ] = lightPos + halfWidth - halfHeight;		rectCoords[ 1 ] = lightPos - halfWidth - halfHeight;
		rectCoords[ 2 ] = lightPos - halfWidth + halfHeight;
		rectCoords[ 3 ] = lightPos + halfWidth + halfHeight;
		vec2 uv = LTC_Uv( normal, viewDir, roughness );
		vec4 t1 = texture2D( ltc_1, uv );
		vec4 t2 = texture2D( ltc_2, uv );
		mat3 mInv = mat3(
			vec3( t1.x, 0, t1.y ),
			vec3(    0, 1,    0 ),
			vec3( t1.z, 0, t1.w )
		);
		vec3 fresnel = ( material.specularColorBlended * t2.x + ( material.specularF90 - material.specularColorBlended ) * t2.y );
		reflectedLight.directSpecular += lightColor * fresnel * LTC_Evaluate( normal, viewDir, position, mInv, rectCoords );
		reflectedLight.directDiffuse += lightColor * material.diffuseContribution * LTC_Evaluate( normal, viewDir, position, mat3( 1.0 ), rectCoords );
		#ifdef USE_CLEARCOAT
			vec3 Ncc = geometryClearcoatNormal;
			vec2 uvClearcoat = LTC_Uv( Ncc, viewDir, material.clearcoatRoughness );
			vec4 t1Clearcoat = texture2D( ltc_1, uvClearcoat );
			vec4 t2Clearcoat = texture2D( ltc_2, uvClearcoat );
			mat3 mInvClearcoat = mat3(
				vec3( t1Clearcoat.x, 0, t1Clearcoat.y ),
				vec3(             0, 1,             0 ),
				vec3( t1Clearcoat.z, 0, t1Clearcoat.w )
			);
			vec3 fresnelClearcoat = material.clearcoatF0 * t2Clearcoat.x + ( material.clearcoatF90 - material.clearcoatF0 ) * t2Clearcoat.y;
			clearcoatSpecularDirect += lightColor * fresnelClearcoat * LTC_Evaluate( Ncc, viewDir, position, mInvClearcoat, rectCoords );
		#endif
	}
#endif
void RE_Direct_Physical( const in IncidentLight directLight, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in PhysicalMaterial material, inout ReflectedLight reflectedLight ) {
	float dotNL = saturate( dot( geometryNormal, directLight.direction ) );
	vec3 irradiance = dotNL * directLight.color;
	#ifdef USE_CLEARCOAT
		float dotNLcc = saturate( dot( geometryClearcoatNormal, directLight.direction ) );
		vec3 ccIrradiance = dotNLcc * directLight.color;
		clearcoatSpecularDirect += ccIrradiance * BRDF_GGX_Clearcoat( directLight.direction, geometryViewDir, geometryClearcoatNormal, material );
	#endif
	#ifdef USE_SHEEN
 
 		sheenSpecularDirect += irradiance * BRDF_Sheen( directLight.direction, geometryViewDir, geometryNormal, material.sheenColor, material.sheenRoughness );
 
 		float sheenAlbedoV = IBLSheenBRDF( geometryNormal, geometryViewDir, material.sheenRoughness );
 		float sheenAlbedoL = IBLSheenBRDF( geometryNormal, directLight.direction, material.sheenRoughness );
 
 		float sheenEnergyComp = 1.0 - max3( material.sheenColor ) * max( sheenAlbedoV, sheenAlbedoL );
 
 		irradiance *= sheenEnergyComp;
 
 	#endif
	vec3 specularBRDF = BRDF_GGX( directLight.direction, geometryViewDir, geometryNormal, material );
	#ifdef USE_RETROREFLECTION
		vec3 retroViewDir = reflect( - geometryViewDir, geometryNormal );
		vec3 retroSpecularBRDF = BRDF_GGX( directLight.direction, retroViewDir, geometryNormal, material );
		specularBRDF = mix( specularBRDF, retroSpecularBRDF, saturate( material.retroreflectivity ) );
	#endif
	reflectedLight.directSpecular += irradiance * specularBRDF * material.multiScatteringCompensation;
	vec3 halfDir = normalize( directLight.direction + geometryViewDir );
	float dotVH = saturate( dot( geometryViewDir, halfDir ) );
	vec3 F = F_Schlick( material.specularColor, material.specularF90, dotVH );
	#ifdef USE_RETROREFLECTION
		vec3 retroHalfDir = normalize( directLight.direction + retroViewDir );
		float dotRetroVH = saturate( dot( retroViewDir, retroHalfDir ) );
		vec3 retroF = F_Schlick( material.specularColor, material.specularF90, dotRetroVH );
		F = mix( F, retroF, saturate( material.retroreflectivity ) );
	#endif
	#ifdef USE_DIFFUSE_ROUGHNESS
		vec3 diffuseBRDF = BRDF_EON( directLight.direction, geometryViewDir, geometryNormal, material.diffuseColor, material.diffuseRoughness ) * ( 1.0 - material.metalness );
	#else
		vec3 diffuseBRDF = BRDF_Lambert( material.diffuseContribution );
	#endif
	reflectedLight.directDiffuse += irradiance * diffuseBRDF * ( 1.0 - F );
}
void RE_IndirectDiffuse_Physical( const in vec3 irradiance, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in PhysicalMaterial material, inout ReflectedLight reflectedLight ) {
	vec3 singleScattering = vec3( 0.0 );
	vec3 multiScattering = vec3( 0.0 );
	#ifdef USE_IRIDESCENCE
		computeMultiscatteringIridescence( material.dfg, material.specularColor, material.specularF90, material.iridescence, material.iridescenceF0Dielectric, singleScattering, multiScattering );
	#else
		computeMultiscattering( material.dfg, material.specularColor, material.specularF90, singleScattering, multiScattering );
	#endif
	#ifdef USE_DIFFUSE_ROUGHNESS
		float dotNV = saturate( dot( geometryNormal, geometryViewDir ) );
		vec3 diffuseAlbedo = EON_DirectionalAlbedo( material.diffuseColor, material.diffuseRoughness, dotNV ) * ( 1.0 - material.metalness );
		vec3 diffuse = irradiance * RECIPROCAL_PI * diffuseAlbedo * ( 1.0 - singleScattering - multiScattering );
	#else
		vec3 diffuse = irradiance * BRDF_Lambert( material.diffuseContribution ) * ( 1.0 - singleScattering - multiScattering );
	#endif
	#ifdef USE_SHEEN
		float sheenAlbedo = IBLSheenBRDF( geometryNormal, geometryViewDir, material.sheenRoughness );
		sheenSpecularIndirect += irradiance * material.sheenColor * sheenAlbedo * RECIPROCAL_PI;
		float sheenEnergyComp = 1.0 - max3( material.sheenColor ) * sheenAlbedo;
		diffuse *= sheenEnergyComp;
	#endif
	reflectedLight.indirectDiffuse += diffuse;
}
void RE_IndirectSpecular_Physical( const in vec3 radiance, const in vec3 irradiance, const in vec3 clearcoatRadiance, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in PhysicalMaterial material, inout ReflectedLight reflectedLight) {
	#ifdef USE_CLEARCOAT
		clearcoatSpecularIndirect += clearcoatRadiance * EnvironmentBRDF( geometryClearcoatNormal, geometryViewDir, material.clearcoatF0, material.clearcoatF90, material.clearcoatRoughness );
	#endif
	#ifdef USE_SHEEN
		sheenSpecularIndirect += irradiance * material.sheenColor * IBLSheenBRDF( geometryNormal, geometryViewDir, material.sheenRoughness ) * RECIPROCAL_PI;
 	#endif
	vec3 singleScatteringDielectric = vec3( 0.0 );
	vec3 multiScatteringDielectric = vec3( 0.0 );
	vec3 singleScatteringMetallic = vec3( 0.0 );
	vec3 multiScatteringMetallic = vec3( 0.0 );
	#ifdef USE_IRIDESCENCE
		computeMultiscatteringIridescence( material.dfg, material.specularColor, material.specularF90, material.iridescence, material.iridescenceF0Dielectric, singleScatteringDielectric, multiScatteringDielectric );
		computeMultiscatteringIridescence( material.dfg, material.diffuseColor, material.specularF90, material.iridescence, material.iridescenceF0Metallic, singleScatteringMetallic, multiScatteringMetallic );
	#else
		computeMultiscattering( material.dfg, material.specularColor, material.specularF90, singleScatteringDielectric, multiScatteringDielectric );
		computeMultiscattering( material.dfg, material.diffuseColor, material.specularF90, singleScatteringMetallic, multiScatteringMetallic );
	#endif
	vec3 singleScattering = mix( singleScatteringDielectric, singleScatteringMetallic, material.metalness );
	vec3 multiScattering = mix( multiScatteringDielectric, multiScatteringMetallic, material.metalness );
	vec3 totalScatteringDielectric = singleScatteringDielectric + multiScatteringDielectric;
	#ifdef USE_DIFFUSE_ROUGHNESS
		float dotNV = saturate( dot( geometryNormal, geometryViewDir ) );
		vec3 diffuse = EON_DirectionalAlbedo( material.diffuseColor, material.diffuseRoughness, dotNV ) * ( 1.0 - material.metalness ) * ( 1.0 - totalScatteringDielectric );
	#else
		vec3 diffuse = material.diffuseContribution * ( 1.0 - totalScatteringDielectric );
	#endif
	vec3 cosineWeightedIrradiance = irradiance * RECIPROCAL_PI;
	vec3 indirectSpecular = radiance * singleScattering;
	indirectSpecular += multiScattering * cosineWeightedIrradiance;
	vec3 indirectDiffuse = diffuse * cosineWeightedIrradiance;
	#ifdef USE_SHEEN
		float sheenAlbedo = IBLSheenBRDF( geometryNormal, geometryViewDir, material.sheenRoughness );
		float sheenEnergyComp = 1.0 - max3( material.sheenColor ) * sheenAlbedo;
		indirectSpecular *= sheenEnergyComp;
		indirectDiffuse *= sheenEnergyComp;
	#endif
	reflectedLight.indirectSpecular += indirectSpecular;
	reflectedLight.indirectDiffuse += indirectDiffuse;
}
#define RE_Direct				RE_Direct_Physical
#define RE_Direct_RectArea		RE_Direct_RectArea_Physical
#define RE_IndirectDiffuse		RE_IndirectDiffuse_Physical
#define RE_IndirectSpecular		RE_IndirectSpecular_Physical
float computeSpecularOcclusion( const in float dotNV, const in float ambientOcclusion, const in float roughness ) {
	return saturate( pow( dotNV + ambientOcclusion, exp2( - 16.0 * roughness - 1.0 ) ) - 1.0 + ambientOcclusion );
}`,Ab=`
vec3 geometryPosition = - vViewPosition;
vec3 geometryNormal = normal;
vec3 geometryViewDir = ( isOrthographic ) ? vec3( 0, 0, 1 ) : normalize( vViewPosition );
vec3 geometryClearcoatNormal = vec3( 0.0 );
#ifdef USE_CLEARCOAT
	geometryClearcoatNormal = clearcoatNormal;
#endif
#ifdef USE_IRIDESCENCE
	float dotNVi = saturate( dot( normal, geometryViewDir ) );
	if ( material.iridescenceThickness == 0.0 ) {
		material.iridescence = 0.0;
	} else {
		material.iridescence = saturate( material.iridescence );
	}
	if ( material.iridescence > 0.0 ) {
		vec3 iridescenceFresnelDielectric = evalIridescence( 1.0, material.iridescenceIOR, dotNVi, material.iridescenceThickness, material.specularColor );
		vec3 iridescenceFresnelMetallic = evalIridescence( 1.0, material.iridescenceIOR, dotNVi, material.iridescenceThickness, material.diffuseColor );
		material.iridescenceFresnel = mix( iridescenceFresnelDielectric, iridescenceFresnelMetallic, material.metalness );
		material.iridescenceF0Dielectric = Schlick_to_F0( iridescenceFresnelDielectric, 1.0, dotNVi );
		material.iridescenceF0Metallic = Schlick_to_F0( iridescenceFresnelMetallic, 1.0, dotNVi );
	}
#endif
#ifdef STANDARD
	float dotNVms = saturate( dot( geometryNormal, geometryViewDir ) );
	material.dfg = texture2D( dfgLUT, vec2( material.roughness, dotNVms ) ).rg;
	#if ( NUM_SUN_LIGHTS > 0 || NUM_DIR_LIGHTS > 0 || NUM_POINT_LIGHTS > 0 || NUM_SPOT_LIGHTS > 0 )
		float EssMs = material.dfg.x + material.dfg.y;
		material.multiScatteringCompensation = 1.0 + material.specularColorBlended * ( 1.0 / EssMs - 1.0 );
	#endif
#endif
IncidentLight directLight;
#if ( NUM_POINT_LIGHTS > 0 ) && defined( RE_Direct )
	PointLight pointLight;
	#if defined( USE_SHADOWMAP ) && NUM_POINT_LIGHT_SHADOWS > 0
	PointLightShadow pointLightShadow;
	#endif
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_POINT_LIGHTS; i ++ ) {
		pointLight = pointLights[ i ];
		getPointLightInfo( pointLight, geometryPosition, directLight );
		#if defined( USE_SHADOWMAP ) && ( UNROLLED_LOOP_INDEX < NUM_POINT_LIGHT_SHADOWS ) && ( defined( SHADOWMAP_TYPE_PCF ) || defined( SHADOWMAP_TYPE_BASIC ) )
		pointLightShadow = pointLightShadows[ i ];
		directLight.color *= ( directLight.visible && receiveShadow ) ? getPointShadow( pointShadowMap[ i ], pointLightShadow.shadowMapSize, pointLightShadow.shadowIntensity, pointLightShadow.shadowBias, pointLightShadow.shadowRadius, vPointShadowCoord[ i ], pointLightShadow.shadowCameraNear, pointLightShadow.shadowCameraFar ) : 1.0;
		#endif
		RE_Direct( directLight, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
	}
	#pragma unroll_loop_end
#endif
#if ( NUM_SPOT_LIGHTS > 0 ) && defined( RE_Direct )
	SpotLight spotLight;
	vec4 spotColor;
	vec3 spotLightCoord;
	bool inSpotLightMap;
	#if defined( USE_SHADOWMAP ) && NUM_SPOT_LIGHT_SHADOWS > 0
	SpotLightShadow spotLightShadow;
	#endif
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_SPOT_LIGHTS; i ++ ) {
		spotLight = spotLights[ i ];
		getSpotLightInfo( spotLight, geometryPosition, directLight );
		#if ( UNROLLED_LOOP_INDEX < NUM_SPOT_LIGHT_SHADOWS_WITH_MAPS )
		#define SPOT_LIGHT_MAP_INDEX UNROLLED_LOOP_INDEX
		#elif ( UNROLLED_LOOP_INDEX < NUM_SPOT_LIGHT_SHADOWS )
		#define SPOT_LIGHT_MAP_INDEX NUM_SPOT_LIGHT_MAPS
		#else
		#define SPOT_LIGHT_MAP_INDEX ( UNROLLED_LOOP_INDEX - NUM_SPOT_LIGHT_SHADOWS + NUM_SPOT_LIGHT_SHADOWS_WITH_MAPS )
		#endif
		#if ( SPOT_LIGHT_MAP_INDEX < NUM_SPOT_LIGHT_MAPS )
			spotLightCoord = vSpotLightCoord[ i ].xyz / vSpotLightCoord[ i ].w;
			inSpotLightMap = all( lessThan( abs( spotLightCoord * 2. - 1. ), vec3( 1.0 ) ) );
			spotColor = texture2D( spotLightMap[ SPOT_LIGHT_MAP_INDEX ], spotLightCoord.xy );
			directLight.color = inSpotLightMap ? directLight.color * spotColor.rgb : directLight.color;
		#endif
		#undef SPOT_LIGHT_MAP_INDEX
		#if defined( USE_SHADOWMAP ) && ( UNROLLED_LOOP_INDEX < NUM_SPOT_LIGHT_SHADOWS )
		spotLightShadow = spotLightShadows[ i ];
		directLight.color *= ( directLight.visible && receiveShadow ) ? getShadow( spotShadowMap[ i ], spotLightShadow.shadowMapSize, spotLightShadow.shadowIntensity, spotLightShadow.shadowBias, spotLightShadow.shadowRadius, vSpotLightCoord[ i ] ) : 1.0;
		#endif
		RE_Direct( directLight, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
	}
	#pragma unroll_loop_end
#endif
#if ( NUM_SUN_LIGHTS > 0 ) && defined( RE_Direct )
	SunLight sunLight;
	#if defined( USE_SHADOWMAP ) && NUM_SUN_LIGHT_SHADOWS > 0
	SunLightShadow sunLightShadow;
	#endif
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_SUN_LIGHTS; i ++ ) {
		sunLight = sunLights[ i ];
		getSunLightInfo( sunLight, directLight );
		#if defined( USE_SHADOWMAP ) && ( UNROLLED_LOOP_INDEX < NUM_SUN_LIGHT_SHADOWS )
		sunLightShadow = sunLightShadows[ i ];
		directLight.color *= ( directLight.visible && receiveShadow ) ? getSunShadow( sunShadowMap[ i ], sunLightShadow, UNROLLED_LOOP_INDEX ) : 1.0;
		#endif
		RE_Direct( directLight, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
	}
	#pragma unroll_loop_end
#endif
#if ( NUM_DIR_LIGHTS > 0 ) && defined( RE_Direct )
	DirectionalLight directionalLight;
	#if defined( USE_SHADOWMAP ) && NUM_DIR_LIGHT_SHADOWS > 0
	DirectionalLightShadow directionalLightShadow;
	#endif
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_DIR_LIGHTS; i ++ ) {
		directionalLight = directionalLights[ i ];
		getDirectionalLightInfo( directionalLight, directLight );
		#if defined( USE_SHADOWMAP ) && ( UNROLLED_LOOP_INDEX < NUM_DIR_LIGHT_SHADOWS )
		directionalLightShadow = directionalLightShadows[ i ];
		directLight.color *= ( directLight.visible && receiveShadow ) ? getShadow( directionalShadowMap[ i ], directionalLightShadow.shadowMapSize, directionalLightShadow.shadowIntensity, directionalLightShadow.shadowBias, directionalLightShadow.shadowRadius, vDirectionalShadowCoord[ i ] ) : 1.0;
		#endif
		RE_Direct( directLight, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
	}
	#pragma unroll_loop_end
#endif
#if ( NUM_RECT_AREA_LIGHTS > 0 ) && defined( RE_Direct_RectArea )
	RectAreaLight rectAreaLight;
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_RECT_AREA_LIGHTS; i ++ ) {
		rectAreaLight = rectAreaLights[ i ];
		RE_Direct_RectArea( rectAreaLight, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
	}
	#pragma unroll_loop_end
#endif
#if defined( RE_IndirectDiffuse )
	vec3 iblIrradiance = vec3( 0.0 );
	vec3 irradiance = getAmbientLightIrradiance( ambientLightColor );
	#if defined( USE_LIGHT_PROBES )
		irradiance += getLightProbeIrradiance( lightProbe, geometryNormal );
	#endif
	#if ( NUM_HEMI_LIGHTS > 0 )
		#pragma unroll_loop_start
		for ( int i = 0; i < NUM_HEMI_LIGHTS; i ++ ) {
			irradiance += getHemisphereLightIrradiance( hemisphereLights[ i ], geometryNormal );
		}
		#pragma unroll_loop_end
	#endif
	#if NUM_LIGHT_PROBE_GRIDS > 0
		vec3 probeWorldPos = ( ( vec4( geometryPosition, 1.0 ) - viewMatrix[ 3 ] ) * viewMatrix ).xyz;
		vec3 probeWorldNormal = transformNormalByInverseViewMatrix( geometryNormal, viewMatrix );
		int probeGrid = - 1;
		#pragma unroll_loop_start
		for ( int i = 0; i < NUM_LIGHT_PROBE_GRIDS; i ++ ) {
			if ( isInsideLightProbeGrid( probeWorldPos, probeWorldNormal, probesMin[ i ], probesMax[ i ], probesResolution[ i ] ) ) probeGrid = UNROLLED_LOOP_INDEX;
		}
		#pragma unroll_loop_end
		#pragma unroll_loop_start
		for ( int i = 0; i < NUM_LIGHT_PROBE_GRIDS; i ++ ) {
			if ( probeGrid == UNROLLED_LOOP_INDEX ) irradiance += getLightProbeGridIrradiance( probesSH[ i ], probesMin[ i ], probesMax[ i ], probesResolution[ i ], probeWorldPos, probeWorldNormal );
		}
		#pragma unroll_loop_end
	#endif
#endif
#if defined( RE_IndirectSpecular )
	vec3 radiance = vec3( 0.0 );
	vec3 clearcoatRadiance = vec3( 0.0 );
#endif`,Rb=`#if defined( RE_IndirectDiffuse )
	#ifdef USE_LIGHTMAP
		vec4 lightMapTexel = texture2D( lightMap, vLightMapUv );
		vec3 lightMapIrradiance = lightMapTexel.rgb * lightMapIntensity;
		irradiance += lightMapIrradiance;
	#endif
	#if defined( USE_ENVMAP ) && defined( ENVMAP_TYPE_PMREM )
		#if defined( STANDARD ) || defined( LAMBERT ) || defined( PHONG )
			iblIrradiance += getIBLIrradiance( geometryNormal );
		#endif
	#endif
#endif
#if defined( USE_ENVMAP ) && defined( RE_IndirectSpecular )
	#ifdef USE_ANISOTROPY
		vec3 iblRadiance = getIBLAnisotropyRadiance( geometryViewDir, geometryNormal, material.roughness, material.anisotropyB, material.anisotropy );
	#else
		vec3 iblRadiance = getIBLRadiance( geometryViewDir, geometryNormal, material.roughness );
	#endif
	#ifdef USE_RETROREFLECTION
		#ifdef USE_ANISOTROPY
			vec3 retroIBLRadiance = getIBLAnisotropyRetroRadiance( geometryViewDir, geometryNormal, material.roughness, material.anisotropyB, material.anisotropy );
		#else
			vec3 retroIBLRadiance = getIBLRetroRadiance( geometryViewDir, geometryNormal, material.roughness );
		#endif
		iblRadiance = mix( iblRadiance, retroIBLRadiance, saturate( material.retroreflectivity ) );
	#endif
	radiance += iblRadiance;
	#ifdef USE_CLEARCOAT
		clearcoatRadiance += getIBLRadiance( geometryViewDir, geometryClearcoatNormal, material.clearcoatRoughness );
	#endif
#endif`,Cb=`#if defined( RE_IndirectDiffuse )
	#if defined( LAMBERT ) || defined( PHONG )
		irradiance += iblIrradiance;
	#endif
	RE_IndirectDiffuse( irradiance, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
#endif
#if defined( RE_IndirectSpecular )
	RE_IndirectSpecular( radiance, iblIrradiance, clearcoatRadiance, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
#endif`,Pb=`#if NUM_LIGHT_PROBE_GRIDS > 0
uniform highp sampler3D probesSH[ NUM_LIGHT_PROBE_GRIDS ];
uniform vec3 probesMin[ NUM_LIGHT_PROBE_GRIDS ];
uniform vec3 probesMax[ NUM_LIGHT_PROBE_GRIDS ];
uniform vec3 probesResolution[ NUM_LIGHT_PROBE_GRIDS ];
bool isInsideLightProbeGrid( vec3 worldPos, vec3 worldNormal, vec3 probesMin, vec3 probesMax, vec3 probesResolution ) {
	vec3 spacing = ( probesMax - probesMin ) / probesResolution;
	vec3 samplePos = worldPos + worldNormal * spacing * 0.5;
	vec3 margin = spacing * 0.01;
	return all( greaterThanEqual( samplePos, probesMin - margin ) ) && all( lessThanEqual( samplePos, probesMax + margin ) );
}
vec3 getLightProbeGridIrradiance( highp sampler3D probesSH, vec3 probesMin, vec3 probesMax, vec3 probesResolution, vec3 worldPos, vec3 worldNormal ) {
	vec3 res = probesResolution;
	vec3 gridRange = probesMax - probesMin;
	vec3 probeSpacing = gridRange / res;
	vec3 samplePos = worldPos + worldNormal * probeSpacing * 0.5;
	vec3 uvw = clamp( ( samplePos - probesMin ) / gridRange, 0.5 / res, 1.0 - 0.5 / res );
	float nz          = res.z;
	float paddedSlices = nz + 2.0;
	float atlasDepth  = 7.0 * paddedSlices;
	float uvZBase     = uvw.z * nz + 1.0;
	vec4 s0 = texture( probesSH, vec3( uvw.xy, ( uvZBase                       ) / atlasDepth ) );
	vec4 s1 = texture( probesSH, vec3( uvw.xy, ( uvZBase +       paddedSlices   ) / atlasDepth ) );
	vec4 s2 = texture( probesSH, vec3( uvw.xy, ( uvZBase + 2.0 * paddedSlices   ) / atlasDepth ) );
	vec4 s3 = texture( probesSH, vec3( uvw.xy, ( uvZBase + 3.0 * paddedSlices   ) / atlasDepth ) );
	vec4 s4 = texture( probesSH, vec3( uvw.xy, ( uvZBase + 4.0 * paddedSlices   ) / atlasDepth ) );
	vec4 s5 = texture( probesSH, vec3( uvw.xy, ( uvZBase + 5.0 * paddedSlices   ) / atlasDepth ) );
	vec4 s6 = texture( probesSH, vec3( uvw.xy, ( uvZBase + 6.0 * paddedSlices   ) / atlasDepth ) );
	vec3 c0 = s0.xyz;
	vec3 c1 = vec3( s0.w, s1.xy );
	vec3 c2 = vec3( s1.zw, s2.x );
	vec3 c3 = s2.yzw;
	vec3 c4 = s3.xyz;
	vec3 c5 = vec3( s3.w, s4.xy );
	vec3 c6 = vec3( s4.zw, s5.x );
	vec3 c7 = s5.yzw;
	vec3 c8 = s6.xyz;
	float x = worldNormal.x, y = worldNormal.y, z = worldNormal.z;
	vec3 result = c0 * 0.886227;
	result += c1 * 2.0 * 0.511664 * y;
	result += c2 * 2.0 * 0.511664 * z;
	result += c3 * 2.0 * 0.511664 * x;
	result += c4 * 2.0 * 0.429043 * x * y;
	result += c5 * 2.0 * 0.429043 * y * z;
	result += c6 * ( 0.743125 * z * z - 0.247708 );
	result += c7 * 2.0 * 0.429043 * x * z;
	result += c8 * 0.429043 * ( x * x - y * y );
	return max( result, vec3( 0.0 ) );
}
#endif`,Lb=`#if defined( USE_LOGARITHMIC_DEPTH_BUFFER )
	gl_FragDepth = vIsPerspective == 0.0 ? gl_FragCoord.z : log2( vFragDepth ) * logDepthBufFC * 0.5;
#endif`,Db=`#if defined( USE_LOGARITHMIC_DEPTH_BUFFER )
	uniform float logDepthBufFC;
	varying float vFragDepth;
	varying float vIsPerspective;
#endif`,Ib=`#ifdef USE_LOGARITHMIC_DEPTH_BUFFER
	varying float vFragDepth;
	varying float vIsPerspective;
#endif`,Nb=`#ifdef USE_LOGARITHMIC_DEPTH_BUFFER
	vFragDepth = 1.0 + gl_Position.w;
	vIsPerspective = float( isPerspectiveMatrix( projectionMatrix ) );
#endif`,Ub=`#ifdef USE_MAP
	vec4 sampledDiffuseColor = texture2D( map, vMapUv );
	#ifdef DECODE_VIDEO_TEXTURE
		sampledDiffuseColor = sRGBTransferEOTF( sampledDiffuseColor );
	#endif
	diffuseColor *= sampledDiffuseColor;
#endif`,Fb=`#ifdef USE_MAP
	uniform sampler2D map;
#endif`,Ob=`#if defined( USE_MAP ) || defined( USE_ALPHAMAP )
	#if defined( USE_POINTS_UV )
		vec2 uv = vUv;
	#else
		vec2 uv = ( uvTransform * vec3( gl_PointCoord.x, 1.0 - gl_PointCoord.y, 1 ) ).xy;
	#endif
#endif
#ifdef USE_MAP
	diffuseColor *= texture2D( map, uv );
#endif
#ifdef USE_ALPHAMAP
	diffuseColor.a *= texture2D( alphaMap, uv ).g;
#endif`,kb=`#if defined( USE_POINTS_UV )
	varying vec2 vUv;
#else
	#if defined( USE_MAP ) || defined( USE_ALPHAMAP )
		uniform mat3 uvTransform;
	#endif
#endif
#ifdef USE_MAP
	uniform sampler2D map;
#endif
#ifdef USE_ALPHAMAP
	uniform sampler2D alphaMap;
#endif`,Bb=`float metalnessFactor = metalness;
#ifdef USE_METALNESSMAP
	vec4 texelMetalness = texture2D( metalnessMap, vMetalnessMapUv );
	metalnessFactor *= texelMetalness.b;
#endif`,zb=`#ifdef USE_METALNESSMAP
	uniform sampler2D metalnessMap;
#endif`,Hb=`#ifdef USE_INSTANCING_MORPH
	float morphTargetInfluences[ MORPHTARGETS_COUNT ];
	float morphTargetBaseInfluence = texelFetch( morphTexture, ivec2( 0, gl_InstanceID ), 0 ).r;
	for ( int i = 0; i < MORPHTARGETS_COUNT; i ++ ) {
		morphTargetInfluences[i] =  texelFetch( morphTexture, ivec2( i + 1, gl_InstanceID ), 0 ).r;
	}
#endif`,Gb=`#if defined( USE_MORPHCOLORS )
	#if defined( USE_COLOR_ALPHA )
		vColor *= morphTargetBaseInfluence;
	#elif defined( USE_COLOR )
		vColor.rgb *= morphTargetBaseInfluence;
	#endif
	for ( int i = 0; i < MORPHTARGETS_COUNT; i ++ ) {
		#if defined( USE_COLOR_ALPHA )
			if ( morphTargetInfluences[ i ] != 0.0 ) vColor += getMorph( gl_VertexID, i, 2 ) * morphTargetInfluences[ i ];
		#elif defined( USE_COLOR )
			if ( morphTargetInfluences[ i ] != 0.0 ) vColor.rgb += getMorph( gl_VertexID, i, 2 ).rgb * morphTargetInfluences[ i ];
		#endif
	}
#endif`,Vb=`#ifdef USE_MORPHNORMALS
	objectNormal *= morphTargetBaseInfluence;
	for ( int i = 0; i < MORPHTARGETS_COUNT; i ++ ) {
		if ( morphTargetInfluences[ i ] != 0.0 ) objectNormal += getMorph( gl_VertexID, i, 1 ).xyz * morphTargetInfluences[ i ];
	}
#endif`,Wb=`#ifdef USE_MORPHTARGETS
	#ifndef USE_INSTANCING_MORPH
		uniform float morphTargetBaseInfluence;
		uniform float morphTargetInfluences[ MORPHTARGETS_COUNT ];
	#endif
	uniform sampler2DArray morphTargetsTexture;
	uniform ivec2 morphTargetsTextureSize;
	vec4 getMorph( const in int vertexIndex, const in int morphTargetIndex, const in int offset ) {
		int texelIndex = vertexIndex * MORPHTARGETS_TEXTURE_STRIDE + offset;
		int y = texelIndex / morphTargetsTextureSize.x;
		int x = texelIndex - y * morphTargetsTextureSize.x;
		ivec3 morphUV = ivec3( x, y, morphTargetIndex );
		return texelFetch( morphTargetsTexture, morphUV, 0 );
	}
#endif`,Xb=`#ifdef USE_MORPHTARGETS
	transformed *= morphTargetBaseInfluence;
	for ( int i = 0; i < MORPHTARGETS_COUNT; i ++ ) {
		if ( morphTargetInfluences[ i ] != 0.0 ) transformed += getMorph( gl_VertexID, i, 0 ).xyz * morphTargetInfluences[ i ];
	}
#endif`,qb=`float faceDirection = gl_FrontFacing ? 1.0 : - 1.0;
#ifdef FLAT_SHADED
	vec3 fdx = dFdx( vViewPosition );
	vec3 fdy = dFdy( vViewPosition );
	vec3 normal = normalize( cross( fdx, fdy ) );
#else
	vec3 normal = normalize( vNormal );
	#ifdef DOUBLE_SIDED
		normal *= faceDirection;
	#endif
#endif
#if defined( USE_NORMALMAP_TANGENTSPACE ) || defined( USE_CLEARCOAT_NORMALMAP ) || defined( USE_ANISOTROPY )
	#ifdef USE_TANGENT
		mat3 tbn = mat3( normalize( vTangent ), normalize( vBitangent ), normal );
	#else
		mat3 tbn = getTangentFrame( - vViewPosition, normal,
		#if defined( USE_NORMALMAP )
			vNormalMapUv
		#elif defined( USE_CLEARCOAT_NORMALMAP )
			vClearcoatNormalMapUv
		#else
			vUv
		#endif
		);
	#endif
	#ifdef DOUBLE_SIDED
		tbn[0] *= faceDirection;
		tbn[1] *= faceDirection;
	#endif
#endif
#ifdef USE_CLEARCOAT_NORMALMAP
	#ifdef USE_TANGENT
		mat3 tbn2 = mat3( normalize( vTangent ), normalize( vBitangent ), normal );
	#else
		mat3 tbn2 = getTangentFrame( - vViewPosition, normal, vClearcoatNormalMapUv );
	#endif
	#ifdef DOUBLE_SIDED
		tbn2[0] *= faceDirection;
		tbn2[1] *= faceDirection;
	#endif
#endif
vec3 nonPerturbedNormal = normal;`,Yb=`#ifdef USE_NORMALMAP_OBJECTSPACE
	normal = texture2D( normalMap, vNormalMapUv ).xyz * 2.0 - 1.0;
	#ifdef FLIP_SIDED
		normal = - normal;
	#endif
	#ifdef DOUBLE_SIDED
		normal = normal * faceDirection;
	#endif
	normal = normalize( normalMatrix * normal );
#elif defined( USE_NORMALMAP_TANGENTSPACE )
	vec3 mapN = texture2D( normalMap, vNormalMapUv ).xyz * 2.0 - 1.0;
	#if defined( USE_PACKED_NORMALMAP )
		mapN = vec3( mapN.xy, sqrt( saturate( 1.0 - dot( mapN.xy, mapN.xy ) ) ) );
	#endif
	mapN.xy *= normalScale;
	normal = normalize( tbn * mapN );
#elif defined( USE_BUMPMAP )
	normal = perturbNormalArb( - vViewPosition, normal, dHdxy_fwd(), faceDirection );
#endif`,$b=`#ifndef FLAT_SHADED
	varying vec3 vNormal;
	#ifdef USE_TANGENT
		varying vec3 vTangent;
		varying vec3 vBitangent;
	#endif
#endif`,Kb=`#ifndef FLAT_SHADED
	varying vec3 vNormal;
	#ifdef USE_TANGENT
		varying vec3 vTangent;
		varying vec3 vBitangent;
	#endif
#endif`,Zb=`#ifndef FLAT_SHADED
	vNormal = normalize( transformedNormal );
	#ifdef USE_TANGENT
		vTangent = normalize( transformedTangent );
		vBitangent = normalize( cross( vNormal, vTangent ) * tangent.w );
		#ifdef FLIP_SIDED
			vBitangent = - vBitangent;
		#endif
	#endif
#endif`,jb=`#ifdef USE_NORMALMAP
	uniform sampler2D normalMap;
	uniform vec2 normalScale;
#endif
#ifdef USE_NORMALMAP_OBJECTSPACE
	uniform mat3 normalMatrix;
#endif
#if ! defined ( USE_TANGENT ) && ( defined ( USE_NORMALMAP_TANGENTSPACE ) || defined ( USE_CLEARCOAT_NORMALMAP ) || defined( USE_ANISOTROPY ) )
	mat3 getTangentFrame( vec3 eye_pos, vec3 surf_norm, vec2 uv ) {
		vec3 q0 = dFdx( eye_pos.xyz );
		vec3 q1 = dFdy( eye_pos.xyz );
		vec2 st0 = dFdx( uv.st );
		vec2 st1 = dFdy( uv.st );
		vec3 N = surf_norm;
		vec3 q1perp = cross( q1, N );
		vec3 q0perp = cross( N, q0 );
		vec3 T = q1perp * st0.x + q0perp * st1.x;
		vec3 B = q1perp * st0.y + q0perp * st1.y;
		float det = max( dot( T, T ), dot( B, B ) );
		float scale = ( det == 0.0 ) ? 0.0 : inversesqrt( det );
		return mat3( T * scale, B * scale, N );
	}
#endif`,Jb=`#ifdef USE_CLEARCOAT
	vec3 clearcoatNormal = nonPerturbedNormal;
#endif`,Qb=`#ifdef USE_CLEARCOAT_NORMALMAP
	vec3 clearcoatMapN = texture2D( clearcoatNormalMap, vClearcoatNormalMapUv ).xyz * 2.0 - 1.0;
	clearcoatMapN.xy *= clearcoatNormalScale;
	clearcoatNormal = normalize( tbn2 * clearcoatMapN );
#endif`,eE=`#ifdef USE_CLEARCOATMAP
	uniform sampler2D clearcoatMap;
#endif
#ifdef USE_CLEARCOAT_NORMALMAP
	uniform sampler2D clearcoatNormalMap;
	uniform vec2 clearcoatNormalScale;
#endif
#ifdef USE_CLEARCOAT_ROUGHNESSMAP
	uniform sampler2D clearcoatRoughnessMap;
#endif`,tE=`#ifdef USE_IRIDESCENCEMAP
	uniform sampler2D iridescenceMap;
#endif
#ifdef USE_IRIDESCENCE_THICKNESSMAP
	uniform sampler2D iridescenceThicknessMap;
#endif`,nE=`#ifdef OPAQUE
diffuseColor.a = 1.0;
#endif
#ifdef USE_TRANSMISSION
diffuseColor.a *= material.transmissionAlpha;
#endif
gl_FragColor = vec4( outgoingLight, diffuseColor.a );`,iE=`vec3 packNormalToRGB( const in vec3 normal ) {
	return normalize( normal ) * 0.5 + 0.5;
}
vec3 unpackRGBToNormal( const in vec3 rgb ) {
	return 2.0 * rgb.xyz - 1.0;
}
const float PackUpscale = 256. / 255.;const float UnpackDownscale = 255. / 256.;const float ShiftRight8 = 1. / 256.;
const float Inv255 = 1. / 255.;
const vec4 PackFactors = vec4( 1.0, 256.0, 256.0 * 256.0, 256.0 * 256.0 * 256.0 );
const vec2 UnpackFactors2 = vec2( UnpackDownscale, 1.0 / PackFactors.g );
const vec3 UnpackFactors3 = vec3( UnpackDownscale / PackFactors.rg, 1.0 / PackFactors.b );
const vec4 UnpackFactors4 = vec4( UnpackDownscale / PackFactors.rgb, 1.0 / PackFactors.a );
vec4 packDepthToRGBA( const in float v ) {
	if( v <= 0.0 )
		return vec4( 0., 0., 0., 0. );
	if( v >= 1.0 )
		return vec4( 1., 1., 1., 1. );
	float vuf;
	float af = modf( v * PackFactors.a, vuf );
	float bf = modf( vuf * ShiftRight8, vuf );
	float gf = modf( vuf * ShiftRight8, vuf );
	return vec4( vuf * Inv255, gf * PackUpscale, bf * PackUpscale, af );
}
vec3 packDepthToRGB( const in float v ) {
	if( v <= 0.0 )
		return vec3( 0., 0., 0. );
	if( v >= 1.0 )
		return vec3( 1., 1., 1. );
	float vuf;
	float bf = modf( v * PackFactors.b, vuf );
	float gf = modf( vuf * ShiftRight8, vuf );
	return vec3( vuf * Inv255, gf * PackUpscale, bf );
}
vec2 packDepthToRG( const in float v ) {
	if( v <= 0.0 )
		return vec2( 0., 0. );
	if( v >= 1.0 )
		return vec2( 1., 1. );
	float vuf;
	float gf = modf( v * 256., vuf );
	return vec2( vuf * Inv255, gf );
}
float unpackRGBAToDepth( const in vec4 v ) {
	return dot( v, UnpackFactors4 );
}
float unpackRGBToDepth( const in vec3 v ) {
	return dot( v, UnpackFactors3 );
}
float unpackRGToDepth( const in vec2 v ) {
	return v.r * UnpackFactors2.r + v.g * UnpackFactors2.g;
}
vec4 pack2HalfToRGBA( const in vec2 v ) {
	vec4 r = vec4( v.x, fract( v.x * 255.0 ), v.y, fract( v.y * 255.0 ) );
	return vec4( r.x - r.y / 255.0, r.y, r.z - r.w / 255.0, r.w );
}
vec2 unpackRGBATo2Half( const in vec4 v ) {
	return vec2( v.x + ( v.y / 255.0 ), v.z + ( v.w / 255.0 ) );
}
float viewZToOrthographicDepth( const in float viewZ, const in float near, const in float far ) {
	return ( viewZ + near ) / ( near - far );
}
float orthographicDepthToViewZ( const in float depth, const in float near, const in float far ) {
	#ifdef USE_REVERSED_DEPTH_BUFFER
	
		return depth * ( far - near ) - far;
	#else
		return depth * ( near - far ) - near;
	#endif
}
float viewZToPerspectiveDepth( const in float viewZ, const in float near, const in float far ) {
	return ( ( near + viewZ ) * far ) / ( ( far - near ) * viewZ );
}
float perspectiveDepthToViewZ( const in float depth, const in float near, const in float far ) {
	
	#ifdef USE_REVERSED_DEPTH_BUFFER
		return ( near * far ) / ( ( near - far ) * depth - near );
	#else
		return ( near * far ) / ( ( far - near ) * depth - far );
	#endif
}`,rE=`#ifdef PREMULTIPLIED_ALPHA
	gl_FragColor.rgb *= gl_FragColor.a;
#endif`,sE=`vec4 mvPosition = vec4( transformed, 1.0 );
#ifdef USE_BATCHING
	mvPosition = batchingMatrix * mvPosition;
#endif
#ifdef USE_INSTANCING
	mvPosition = instanceMatrix * mvPosition;
#endif
mvPosition = modelViewMatrix * mvPosition;
gl_Position = projectionMatrix * mvPosition;`,oE=`#ifdef DITHERING
	gl_FragColor.rgb = dithering( gl_FragColor.rgb );
#endif`,aE=`#ifdef DITHERING
	vec3 dithering( vec3 color ) {
		float grid_position = rand( gl_FragCoord.xy );
		vec3 dither_shift_RGB = vec3( 0.25 / 255.0, -0.25 / 255.0, 0.25 / 255.0 );
		dither_shift_RGB = mix( 2.0 * dither_shift_RGB, -2.0 * dither_shift_RGB, grid_position );
		return color + dither_shift_RGB;
	}
#endif`,lE=`float roughnessFactor = roughness;
#ifdef USE_ROUGHNESSMAP
	vec4 texelRoughness = texture2D( roughnessMap, vRoughnessMapUv );
	roughnessFactor *= texelRoughness.g;
#endif`,cE=`#ifdef USE_ROUGHNESSMAP
	uniform sampler2D roughnessMap;
#endif`,uE=`#if NUM_SPOT_LIGHT_COORDS > 0
	varying vec4 vSpotLightCoord[ NUM_SPOT_LIGHT_COORDS ];
#endif
#if NUM_SPOT_LIGHT_MAPS > 0
	uniform sampler2D spotLightMap[ NUM_SPOT_LIGHT_MAPS ];
#endif
#ifdef USE_SHADOWMAP
	#if NUM_SUN_LIGHT_SHADOWS > 0
		#define SUN_LIGHT_CASCADES 2
		#if defined( SHADOWMAP_TYPE_PCF )
			uniform sampler2DShadow sunShadowMap[ NUM_SUN_LIGHT_SHADOWS ];
		#else
			uniform sampler2D sunShadowMap[ NUM_SUN_LIGHT_SHADOWS ];
		#endif
		uniform mat4 sunShadowMatrix[ NUM_SUN_LIGHT_SHADOWS * SUN_LIGHT_CASCADES ];
		uniform vec4 sunShadowCascade[ NUM_SUN_LIGHT_SHADOWS * SUN_LIGHT_CASCADES ];
		varying vec4 vSunShadowWorldPosition;
		varying vec3 vSunShadowWorldNormal;
		struct SunLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
		};
		uniform SunLightShadow sunLightShadows[ NUM_SUN_LIGHT_SHADOWS ];
	#endif
	#if NUM_DIR_LIGHT_SHADOWS > 0
		#if defined( SHADOWMAP_TYPE_PCF )
			uniform sampler2DShadow directionalShadowMap[ NUM_DIR_LIGHT_SHADOWS ];
		#else
			uniform sampler2D directionalShadowMap[ NUM_DIR_LIGHT_SHADOWS ];
		#endif
		varying vec4 vDirectionalShadowCoord[ NUM_DIR_LIGHT_SHADOWS ];
		struct DirectionalLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
		};
		uniform DirectionalLightShadow directionalLightShadows[ NUM_DIR_LIGHT_SHADOWS ];
	#endif
	#if NUM_SPOT_LIGHT_SHADOWS > 0
		#if defined( SHADOWMAP_TYPE_PCF )
			uniform sampler2DShadow spotShadowMap[ NUM_SPOT_LIGHT_SHADOWS ];
		#else
			uniform sampler2D spotShadowMap[ NUM_SPOT_LIGHT_SHADOWS ];
		#endif
		struct SpotLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
		};
		uniform SpotLightShadow spotLightShadows[ NUM_SPOT_LIGHT_SHADOWS ];
	#endif
	#if NUM_POINT_LIGHT_SHADOWS > 0
		#if defined( SHADOWMAP_TYPE_PCF )
			uniform samplerCubeShadow pointShadowMap[ NUM_POINT_LIGHT_SHADOWS ];
		#elif defined( SHADOWMAP_TYPE_BASIC )
			uniform samplerCube pointShadowMap[ NUM_POINT_LIGHT_SHADOWS ];
		#endif
		varying vec4 vPointShadowCoord[ NUM_POINT_LIGHT_SHADOWS ];
		struct PointLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
			float shadowCameraNear;
			float shadowCameraFar;
		};
		uniform PointLightShadow pointLightShadows[ NUM_POINT_LIGHT_SHADOWS ];
	#endif
	#if defined( SHADOWMAP_TYPE_PCF )
		float interleavedGradientNoise( vec2 position ) {
			return fract( 52.9829189 * fract( dot( position, vec2( 0.06711056, 0.00583715 ) ) ) );
		}
		vec2 vogelDiskSample( int sampleIndex, int samplesCount, float phi ) {
			const float goldenAngle = 2.399963229728653;
			float r = sqrt( ( float( sampleIndex ) + 0.5 ) / float( samplesCount ) );
			float theta = float( sampleIndex ) * goldenAngle + phi;
			return vec2( cos( theta ), sin( theta ) ) * r;
		}
	#endif
	#if defined( SHADOWMAP_TYPE_PCF )
		float getShadow( sampler2DShadow shadowMap, vec2 shadowMapSize, float shadowIntensity, float shadowBias, float shadowRadius, vec4 shadowCoord ) {
			float shadow = 1.0;
			shadowCoord.xyz /= shadowCoord.w;
			#ifdef USE_REVERSED_DEPTH_BUFFER
				shadowCoord.z -= shadowBias;
			#else
				shadowCoord.z += shadowBias;
			#endif
			bool inFrustum = shadowCoord.x >= 0.0 && shadowCoord.x <= 1.0 && shadowCoord.y >= 0.0 && shadowCoord.y <= 1.0;
			bool frustumTest = inFrustum && shadowCoord.z <= 1.0;
			if ( frustumTest ) {
				vec2 texelSize = vec2( 1.0 ) / shadowMapSize;
				vec2 radius = shadowRadius * texelSize;
				float phi = interleavedGradientNoise( gl_FragCoord.xy ) * PI2;
				shadow = (
					texture( shadowMap, vec3( shadowCoord.xy + vogelDiskSample( 0, 5, phi ) * radius, shadowCoord.z ) ) +
					texture( shadowMap, vec3( shadowCoord.xy + vogelDiskSample( 1, 5, phi ) * radius, shadowCoord.z ) ) +
					texture( shadowMap, vec3( shadowCoord.xy + vogelDiskSample( 2, 5, phi ) * radius, shadowCoord.z ) ) +
					texture( shadowMap, vec3( shadowCoord.xy + vogelDiskSample( 3, 5, phi ) * radius, shadowCoord.z ) ) +
					texture( shadowMap, vec3( shadowCoord.xy + vogelDiskSample( 4, 5, phi ) * radius, shadowCoord.z ) )
				) * 0.2;
			}
			return mix( 1.0, shadow, shadowIntensity );
		}
	#elif defined( SHADOWMAP_TYPE_VSM )
		float getShadow( sampler2D shadowMap, vec2 shadowMapSize, float shadowIntensity, float shadowBias, float shadowRadius, vec4 shadowCoord ) {
			float shadow = 1.0;
			shadowCoord.xyz /= shadowCoord.w;
			#ifdef USE_REVERSED_DEPTH_BUFFER
				shadowCoord.z -= shadowBias;
			#else
				shadowCoord.z += shadowBias;
			#endif
			bool inFrustum = shadowCoord.x >= 0.0 && shadowCoord.x <= 1.0 && shadowCoord.y >= 0.0 && shadowCoord.y <= 1.0;
			bool frustumTest = inFrustum && shadowCoord.z <= 1.0;
			if ( frustumTest ) {
				vec2 distribution = texture2D( shadowMap, shadowCoord.xy ).rg;
				float mean = distribution.x;
				float variance = distribution.y * distribution.y;
				#ifdef USE_REVERSED_DEPTH_BUFFER
					float hard_shadow = step( mean, shadowCoord.z );
				#else
					float hard_shadow = step( shadowCoord.z, mean );
				#endif
				
				if ( hard_shadow == 1.0 ) {
					shadow = 1.0;
				} else {
					variance = max( variance, 0.0000001 );
					float d = shadowCoord.z - mean;
					float p_max = variance / ( variance + d * d );
					p_max = clamp( ( p_max - 0.3 ) / 0.65, 0.0, 1.0 );
					shadow = max( hard_shadow, p_max );
				}
			}
			return mix( 1.0, shadow, shadowIntensity );
		}
	#else
		float getShadow( sampler2D shadowMap, vec2 shadowMapSize, float shadowIntensity, float shadowBias, float shadowRadius, vec4 shadowCoord ) {
			float shadow = 1.0;
			shadowCoord.xyz /= shadowCoord.w;
			#ifdef USE_REVERSED_DEPTH_BUFFER
				shadowCoord.z -= shadowBias;
			#else
				shadowCoord.z += shadowBias;
			#endif
			bool inFrustum = shadowCoord.x >= 0.0 && shadowCoord.x <= 1.0 && shadowCoord.y >= 0.0 && shadowCoord.y <= 1.0;
			bool frustumTest = inFrustum && shadowCoord.z <= 1.0;
			if ( frustumTest ) {
				float depth = texture2D( shadowMap, shadowCoord.xy ).r;
				#ifdef USE_REVERSED_DEPTH_BUFFER
					shadow = step( depth, shadowCoord.z );
				#else
					shadow = step( shadowCoord.z, depth );
				#endif
			}
			return mix( 1.0, shadow, shadowIntensity );
		}
	#endif
	#if NUM_SUN_LIGHT_SHADOWS > 0
		float getSunShadow(
			#if defined( SHADOWMAP_TYPE_PCF )
				sampler2DShadow shadowMap,
			#else
				sampler2D shadowMap,
			#endif
			SunLightShadow sunLightShadow,
			int shadowIndex
		) {
			vec4 shadowWorldPosition = vec4( vSunShadowWorldPosition.xyz + vSunShadowWorldNormal * sunLightShadow.shadowNormalBias, 1.0 );
			float viewDepth = vSunShadowWorldPosition.w;
			int cascadeOffset = shadowIndex * SUN_LIGHT_CASCADES;
			float shadow = 1.0;
			for ( int i = SUN_LIGHT_CASCADES - 1; i >= 0; i -- ) {
				vec4 cascade = sunShadowCascade[ cascadeOffset + i ];
				if ( viewDepth >= cascade.x && viewDepth < cascade.y ) {
					float cascadeShadow = getShadow(
						shadowMap,
						sunLightShadow.shadowMapSize,
						sunLightShadow.shadowIntensity,
						sunLightShadow.shadowBias,
						sunLightShadow.shadowRadius,
						sunShadowMatrix[ cascadeOffset + i ] * shadowWorldPosition
					);
					shadow = mix( cascadeShadow, shadow, smoothstep( cascade.z, cascade.y, viewDepth ) );
				}
			}
			return shadow;
		}
	#endif
	#if NUM_POINT_LIGHT_SHADOWS > 0
	#if defined( SHADOWMAP_TYPE_PCF )
	float getPointShadow( samplerCubeShadow shadowMap, vec2 shadowMapSize, float shadowIntensity, float shadowBias, float shadowRadius, vec4 shadowCoord, float shadowCameraNear, float shadowCameraFar ) {
		float shadow = 1.0;
		vec3 lightToPosition = shadowCoord.xyz;
		vec3 bd3D = normalize( lightToPosition );
		vec3 absVec = abs( lightToPosition );
		float viewSpaceZ = max( max( absVec.x, absVec.y ), absVec.z );
		if ( viewSpaceZ - shadowCameraFar <= 0.0 && viewSpaceZ - shadowCameraNear >= 0.0 ) {
			float lightDistance = length( lightToPosition );
			float depthRange = shadowCameraFar - shadowCameraNear;
			#ifdef USE_REVERSED_DEPTH_BUFFER
				float depthA = - shadowCameraNear / depthRange - shadowBias;
				float depthB = shadowCameraNear * shadowCameraFar / ( depthRange * lightDistance );
			#else
				float depthA = shadowCameraFar / depthRange + shadowBias;
				float depthB = - shadowCameraNear * shadowCameraFar / ( depthRange * lightDistance );
			#endif
			float texelSize = shadowRadius / shadowMapSize.x;
			vec3 absDir = abs( bd3D );
			vec3 tangent = absDir.x > absDir.z ? vec3( 0.0, 1.0, 0.0 ) : vec3( 1.0, 0.0, 0.0 );
			tangent = normalize( cross( bd3D, tangent ) );
			vec3 bitangent = cross( bd3D, tangent );
			float phi = interleavedGradientNoise( gl_FragCoord.xy ) * PI2;
			shadow = 0.0;
			for ( int i = 0; i < 5; i ++ ) {
				vec2 offset = vogelDiskSample( i, 5, phi );
				vec3 direction = bd3D + ( tangent * offset.x + bitangent * offset.y ) * texelSize;
				vec3 absDirection = abs( direction );
				float dp = depthA + depthB / max( max( absDirection.x, absDirection.y ), absDirection.z );
				shadow += texture( shadowMap, vec4( direction, dp ) );
			}
			shadow *= 0.2;
		}
		return mix( 1.0, shadow, shadowIntensity );
	}
	#elif defined( SHADOWMAP_TYPE_BASIC )
	float getPointShadow( samplerCube shadowMap, vec2 shadowMapSize, float shadowIntensity, float shadowBias, float shadowRadius, vec4 shadowCoord, float shadowCameraNear, float shadowCameraFar ) {
		float shadow = 1.0;
		vec3 lightToPosition = shadowCoord.xyz;
		vec3 absVec = abs( lightToPosition );
		float viewSpaceZ = max( max( absVec.x, absVec.y ), absVec.z );
		if ( viewSpaceZ - shadowCameraFar <= 0.0 && viewSpaceZ - shadowCameraNear >= 0.0 ) {
			float dp = ( shadowCameraFar * ( viewSpaceZ - shadowCameraNear ) ) / ( viewSpaceZ * ( shadowCameraFar - shadowCameraNear ) );
			dp += shadowBias;
			vec3 bd3D = normalize( lightToPosition );
			float depth = textureCube( shadowMap, bd3D ).r;
			#ifdef USE_REVERSED_DEPTH_BUFFER
				depth = 1.0 - depth;
			#endif
			shadow = step( dp, depth );
		}
		return mix( 1.0, shadow, shadowIntensity );
	}
	#endif
	#endif
#endif`,hE=`#if NUM_SPOT_LIGHT_COORDS > 0
	uniform mat4 spotLightMatrix[ NUM_SPOT_LIGHT_COORDS ];
	varying vec4 vSpotLightCoord[ NUM_SPOT_LIGHT_COORDS ];
#endif
#ifdef USE_SHADOWMAP
	#if NUM_SUN_LIGHT_SHADOWS > 0
		varying vec4 vSunShadowWorldPosition;
		varying vec3 vSunShadowWorldNormal;
	#endif
	#if NUM_DIR_LIGHT_SHADOWS > 0
		uniform mat4 directionalShadowMatrix[ NUM_DIR_LIGHT_SHADOWS ];
		varying vec4 vDirectionalShadowCoord[ NUM_DIR_LIGHT_SHADOWS ];
		struct DirectionalLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
		};
		uniform DirectionalLightShadow directionalLightShadows[ NUM_DIR_LIGHT_SHADOWS ];
	#endif
	#if NUM_SPOT_LIGHT_SHADOWS > 0
		struct SpotLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
		};
		uniform SpotLightShadow spotLightShadows[ NUM_SPOT_LIGHT_SHADOWS ];
	#endif
	#if NUM_POINT_LIGHT_SHADOWS > 0
		uniform mat4 pointShadowMatrix[ NUM_POINT_LIGHT_SHADOWS ];
		varying vec4 vPointShadowCoord[ NUM_POINT_LIGHT_SHADOWS ];
		struct PointLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
			float shadowCameraNear;
			float shadowCameraFar;
		};
		uniform PointLightShadow pointLightShadows[ NUM_POINT_LIGHT_SHADOWS ];
	#endif
#endif`,fE=`#if ( defined( USE_SHADOWMAP ) && ( NUM_DIR_LIGHT_SHADOWS > 0 || NUM_SUN_LIGHT_SHADOWS > 0 || NUM_POINT_LIGHT_SHADOWS > 0 ) ) || ( NUM_SPOT_LIGHT_COORDS > 0 )
	#ifdef HAS_NORMAL
		vec3 shadowWorldNormal = transformNormalByInverseViewMatrix( transformedNormal, viewMatrix );
	#else
		vec3 shadowWorldNormal = vec3( 0.0 );
	#endif
	vec4 shadowWorldPosition;
#endif
#if defined( USE_SHADOWMAP )
	#if NUM_SUN_LIGHT_SHADOWS > 0
		vSunShadowWorldPosition = vec4( worldPosition.xyz, - mvPosition.z );
		vSunShadowWorldNormal = shadowWorldNormal;
	#endif
	#if NUM_DIR_LIGHT_SHADOWS > 0
		#pragma unroll_loop_start
		for ( int i = 0; i < NUM_DIR_LIGHT_SHADOWS; i ++ ) {
			shadowWorldPosition = worldPosition + vec4( shadowWorldNormal * directionalLightShadows[ i ].shadowNormalBias, 0 );
			vDirectionalShadowCoord[ i ] = directionalShadowMatrix[ i ] * shadowWorldPosition;
		}
		#pragma unroll_loop_end
	#endif
	#if NUM_POINT_LIGHT_SHADOWS > 0
		#pragma unroll_loop_start
		for ( int i = 0; i < NUM_POINT_LIGHT_SHADOWS; i ++ ) {
			shadowWorldPosition = worldPosition + vec4( shadowWorldNormal * pointLightShadows[ i ].shadowNormalBias, 0 );
			vPointShadowCoord[ i ] = pointShadowMatrix[ i ] * shadowWorldPosition;
		}
		#pragma unroll_loop_end
	#endif
#endif
#if NUM_SPOT_LIGHT_COORDS > 0
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_SPOT_LIGHT_COORDS; i ++ ) {
		shadowWorldPosition = worldPosition;
		#if ( defined( USE_SHADOWMAP ) && UNROLLED_LOOP_INDEX < NUM_SPOT_LIGHT_SHADOWS )
			shadowWorldPosition.xyz += shadowWorldNormal * spotLightShadows[ i ].shadowNormalBias;
		#endif
		vSpotLightCoord[ i ] = spotLightMatrix[ i ] * shadowWorldPosition;
	}
	#pragma unroll_loop_end
#endif`,dE=`float getShadowMask() {
	float shadow = 1.0;
	#ifdef USE_SHADOWMAP
	#if NUM_SUN_LIGHT_SHADOWS > 0
	SunLightShadow sunLight;
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_SUN_LIGHT_SHADOWS; i ++ ) {
		sunLight = sunLightShadows[ i ];
		shadow *= receiveShadow ? getSunShadow( sunShadowMap[ i ], sunLight, UNROLLED_LOOP_INDEX ) : 1.0;
	}
	#pragma unroll_loop_end
	#endif
	#if NUM_DIR_LIGHT_SHADOWS > 0
	DirectionalLightShadow directionalLight;
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_DIR_LIGHT_SHADOWS; i ++ ) {
		directionalLight = directionalLightShadows[ i ];
		shadow *= receiveShadow ? getShadow( directionalShadowMap[ i ], directionalLight.shadowMapSize, directionalLight.shadowIntensity, directionalLight.shadowBias, directionalLight.shadowRadius, vDirectionalShadowCoord[ i ] ) : 1.0;
	}
	#pragma unroll_loop_end
	#endif
	#if NUM_SPOT_LIGHT_SHADOWS > 0
	SpotLightShadow spotLight;
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_SPOT_LIGHT_SHADOWS; i ++ ) {
		spotLight = spotLightShadows[ i ];
		shadow *= receiveShadow ? getShadow( spotShadowMap[ i ], spotLight.shadowMapSize, spotLight.shadowIntensity, spotLight.shadowBias, spotLight.shadowRadius, vSpotLightCoord[ i ] ) : 1.0;
	}
	#pragma unroll_loop_end
	#endif
	#if NUM_POINT_LIGHT_SHADOWS > 0 && ( defined( SHADOWMAP_TYPE_PCF ) || defined( SHADOWMAP_TYPE_BASIC ) )
	PointLightShadow pointLight;
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_POINT_LIGHT_SHADOWS; i ++ ) {
		pointLight = pointLightShadows[ i ];
		shadow *= receiveShadow ? getPointShadow( pointShadowMap[ i ], pointLight.shadowMapSize, pointLight.shadowIntensity, pointLight.shadowBias, pointLight.shadowRadius, vPointShadowCoord[ i ], pointLight.shadowCameraNear, pointLight.shadowCameraFar ) : 1.0;
	}
	#pragma unroll_loop_end
	#endif
	#endif
	return shadow;
}`,pE=`#ifdef USE_SKINNING
	mat4 boneMatX = getBoneMatrix( skinIndex.x );
	mat4 boneMatY = getBoneMatrix( skinIndex.y );
	mat4 boneMatZ = getBoneMatrix( skinIndex.z );
	mat4 boneMatW = getBoneMatrix( skinIndex.w );
#endif`,mE=`#ifdef USE_SKINNING
	uniform mat4 bindMatrix;
	uniform mat4 bindMatrixInverse;
	uniform highp sampler2D boneTexture;
	mat4 getBoneMatrix( const in float i ) {
		int size = textureSize( boneTexture, 0 ).x;
		int j = int( i ) * 4;
		int x = j % size;
		int y = j / size;
		vec4 v1 = texelFetch( boneTexture, ivec2( x, y ), 0 );
		vec4 v2 = texelFetch( boneTexture, ivec2( x + 1, y ), 0 );
		vec4 v3 = texelFetch( boneTexture, ivec2( x + 2, y ), 0 );
		vec4 v4 = texelFetch( boneTexture, ivec2( x + 3, y ), 0 );
		return mat4( v1, v2, v3, v4 );
	}
#endif`,gE=`#ifdef USE_SKINNING
	vec4 skinVertex = bindMatrix * vec4( transformed, 1.0 );
	vec4 skinned = vec4( 0.0 );
	skinned += boneMatX * skinVertex * skinWeight.x;
	skinned += boneMatY * skinVertex * skinWeight.y;
	skinned += boneMatZ * skinVertex * skinWeight.z;
	skinned += boneMatW * skinVertex * skinWeight.w;
	transformed = ( bindMatrixInverse * skinned ).xyz;
#endif`,_E=`#ifdef USE_SKINNING
	mat4 skinMatrix = mat4( 0.0 );
	skinMatrix += skinWeight.x * boneMatX;
	skinMatrix += skinWeight.y * boneMatY;
	skinMatrix += skinWeight.z * boneMatZ;
	skinMatrix += skinWeight.w * boneMatW;
	skinMatrix = bindMatrixInverse * skinMatrix * bindMatrix;
	objectNormal = vec4( skinMatrix * vec4( objectNormal, 0.0 ) ).xyz;
	#ifdef USE_TANGENT
		objectTangent = vec4( skinMatrix * vec4( objectTangent, 0.0 ) ).xyz;
	#endif
#endif`,vE=`float specularStrength;
#ifdef USE_SPECULARMAP
	vec4 texelSpecular = texture2D( specularMap, vSpecularMapUv );
	specularStrength = texelSpecular.r;
#else
	specularStrength = 1.0;
#endif`,xE=`#ifdef USE_SPECULARMAP
	uniform sampler2D specularMap;
#endif`,yE=`#if defined( TONE_MAPPING )
	gl_FragColor.rgb = toneMapping( gl_FragColor.rgb );
#endif`,SE=`#ifndef saturate
#define saturate( a ) clamp( a, 0.0, 1.0 )
#endif
uniform float toneMappingExposure;
vec3 LinearToneMapping( vec3 color ) {
	return saturate( toneMappingExposure * color );
}
vec3 ReinhardToneMapping( vec3 color ) {
	color *= toneMappingExposure;
	return saturate( color / ( vec3( 1.0 ) + color ) );
}
vec3 CineonToneMapping( vec3 color ) {
	color *= toneMappingExposure;
	color = max( vec3( 0.0 ), color - 0.004 );
	return pow( ( color * ( 6.2 * color + 0.5 ) ) / ( color * ( 6.2 * color + 1.7 ) + 0.06 ), vec3( 2.2 ) );
}
vec3 RRTAndODTFit( vec3 v ) {
	vec3 a = v * ( v + 0.0245786 ) - 0.000090537;
	vec3 b = v * ( 0.983729 * v + 0.4329510 ) + 0.238081;
	return a / b;
}
vec3 ACESFilmicToneMapping( vec3 color ) {
	const mat3 ACESInputMat = mat3(
		vec3( 0.59719, 0.07600, 0.02840 ),		vec3( 0.35458, 0.90834, 0.13383 ),
		vec3( 0.04823, 0.01566, 0.83777 )
	);
	const mat3 ACESOutputMat = mat3(
		vec3(  1.60475, -0.10208, -0.00327 ),		vec3( -0.53108,  1.10813, -0.07276 ),
		vec3( -0.07367, -0.00605,  1.07602 )
	);
	color *= toneMappingExposure / 0.6;
	color = ACESInputMat * color;
	color = RRTAndODTFit( color );
	color = ACESOutputMat * color;
	return saturate( color );
}
const mat3 LINEAR_REC2020_TO_LINEAR_SRGB = mat3(
	vec3( 1.6605, - 0.1246, - 0.0182 ),
	vec3( - 0.5876, 1.1329, - 0.1006 ),
	vec3( - 0.0728, - 0.0083, 1.1187 )
);
const mat3 LINEAR_SRGB_TO_LINEAR_REC2020 = mat3(
	vec3( 0.6274, 0.0691, 0.0164 ),
	vec3( 0.3293, 0.9195, 0.0880 ),
	vec3( 0.0433, 0.0113, 0.8956 )
);
vec3 agxDefaultContrastApprox( vec3 x ) {
	vec3 x2 = x * x;
	vec3 x4 = x2 * x2;
	return + 15.5 * x4 * x2
		- 40.14 * x4 * x
		+ 31.96 * x4
		- 6.868 * x2 * x
		+ 0.4298 * x2
		+ 0.1191 * x
		- 0.00232;
}
vec3 AgXToneMapping( vec3 color ) {
	const mat3 AgXInsetMatrix = mat3(
		vec3( 0.856627153315983, 0.137318972929847, 0.11189821299995 ),
		vec3( 0.0951212405381588, 0.761241990602591, 0.0767994186031903 ),
		vec3( 0.0482516061458583, 0.101439036467562, 0.811302368396859 )
	);
	const mat3 AgXOutsetMatrix = mat3(
		vec3( 1.1271005818144368, - 0.1413297634984383, - 0.14132976349843826 ),
		vec3( - 0.11060664309660323, 1.157823702216272, - 0.11060664309660294 ),
		vec3( - 0.016493938717834573, - 0.016493938717834257, 1.2519364065950405 )
	);
	const float AgxMinEv = - 12.47393;	const float AgxMaxEv = 4.026069;
	color *= toneMappingExposure;
	color = LINEAR_SRGB_TO_LINEAR_REC2020 * color;
	color = AgXInsetMatrix * color;
	color = max( color, 1e-10 );	color = log2( color );
	color = ( color - AgxMinEv ) / ( AgxMaxEv - AgxMinEv );
	color = clamp( color, 0.0, 1.0 );
	color = agxDefaultContrastApprox( color );
	color = AgXOutsetMatrix * color;
	color = pow( max( vec3( 0.0 ), color ), vec3( 2.2 ) );
	color = LINEAR_REC2020_TO_LINEAR_SRGB * color;
	color = clamp( color, 0.0, 1.0 );
	return color;
}
vec3 NeutralToneMapping( vec3 color ) {
	const float StartCompression = 0.8 - 0.04;
	const float Desaturation = 0.15;
	color *= toneMappingExposure;
	float x = min( color.r, min( color.g, color.b ) );
	float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
	color -= offset;
	float peak = max( color.r, max( color.g, color.b ) );
	if ( peak < StartCompression ) return color;
	float d = 1. - StartCompression;
	float newPeak = 1. - d * d / ( peak + d - StartCompression );
	color *= newPeak / peak;
	float g = 1. - 1. / ( Desaturation * ( peak - newPeak ) + 1. );
	return mix( color, vec3( newPeak ), g );
}
vec3 CustomToneMapping( vec3 color ) { return color; }`,ME=`#ifdef USE_TRANSMISSION
	material.transmission = transmission;
	material.transmissionAlpha = 1.0;
	material.thickness = thickness;
	material.attenuationDistance = attenuationDistance;
	material.attenuationColor = attenuationColor;
	#ifdef USE_TRANSMISSIONMAP
		material.transmission *= texture2D( transmissionMap, vTransmissionMapUv ).r;
	#endif
	#ifdef USE_THICKNESSMAP
		material.thickness *= texture2D( thicknessMap, vThicknessMapUv ).g;
	#endif
	vec3 pos = vWorldPosition;
	vec3 v = normalize( cameraPosition - pos );
	vec3 n = transformNormalByInverseViewMatrix( normal, viewMatrix );
	vec4 transmitted = getIBLVolumeRefraction(
		n, v, material.roughness, material.diffuseContribution, material.specularColorBlended, material.specularF90,
		pos, modelMatrix, viewMatrix, projectionMatrix, material.dispersion, material.ior, material.thickness,
		material.attenuationColor, material.attenuationDistance );
	material.transmissionAlpha = mix( material.transmissionAlpha, transmitted.a, material.transmission );
	totalDiffuse = mix( totalDiffuse, transmitted.rgb, material.transmission );
#endif`,bE=`#ifdef USE_TRANSMISSION
	uniform float transmission;
	uniform float thickness;
	uniform float attenuationDistance;
	uniform vec3 attenuationColor;
	#ifdef USE_TRANSMISSIONMAP
		uniform sampler2D transmissionMap;
	#endif
	#ifdef USE_THICKNESSMAP
		uniform sampler2D thicknessMap;
	#endif
	uniform vec2 transmissionSamplerSize;
	uniform sampler2D transmissionSamplerMap;
	uniform mat4 modelMatrix;
	uniform mat4 projectionMatrix;
	varying vec3 vWorldPosition;
	float w0( float a ) {
		return ( 1.0 / 6.0 ) * ( a * ( a * ( - a + 3.0 ) - 3.0 ) + 1.0 );
	}
	float w1( float a ) {
		return ( 1.0 / 6.0 ) * ( a *  a * ( 3.0 * a - 6.0 ) + 4.0 );
	}
	float w2( float a ){
		return ( 1.0 / 6.0 ) * ( a * ( a * ( - 3.0 * a + 3.0 ) + 3.0 ) + 1.0 );
	}
	float w3( float a ) {
		return ( 1.0 / 6.0 ) * ( a * a * a );
	}
	float g0( float a ) {
		return w0( a ) + w1( a );
	}
	float g1( float a ) {
		return w2( a ) + w3( a );
	}
	float h0( float a ) {
		return - 1.0 + w1( a ) / ( w0( a ) + w1( a ) );
	}
	float h1( float a ) {
		return 1.0 + w3( a ) / ( w2( a ) + w3( a ) );
	}
	vec4 bicubic( sampler2D tex, vec2 uv, vec4 texelSize, float lod ) {
		uv = uv * texelSize.zw + 0.5;
		vec2 iuv = floor( uv );
		vec2 fuv = fract( uv );
		float g0x = g0( fuv.x );
		float g1x = g1( fuv.x );
		float h0x = h0( fuv.x );
		float h1x = h1( fuv.x );
		float h0y = h0( fuv.y );
		float h1y = h1( fuv.y );
		vec2 p0 = ( vec2( iuv.x + h0x, iuv.y + h0y ) - 0.5 ) * texelSize.xy;
		vec2 p1 = ( vec2( iuv.x + h1x, iuv.y + h0y ) - 0.5 ) * texelSize.xy;
		vec2 p2 = ( vec2( iuv.x + h0x, iuv.y + h1y ) - 0.5 ) * texelSize.xy;
		vec2 p3 = ( vec2( iuv.x + h1x, iuv.y + h1y ) - 0.5 ) * texelSize.xy;
		return g0( fuv.y ) * ( g0x * textureLod( tex, p0, lod ) + g1x * textureLod( tex, p1, lod ) ) +
			g1( fuv.y ) * ( g0x * textureLod( tex, p2, lod ) + g1x * textureLod( tex, p3, lod ) );
	}
	vec4 textureBicubic( sampler2D sampler, vec2 uv, float lod ) {
		vec2 fLodSize = vec2( textureSize( sampler, int( lod ) ) );
		vec2 cLodSize = vec2( textureSize( sampler, int( lod + 1.0 ) ) );
		vec2 fLodSizeInv = 1.0 / fLodSize;
		vec2 cLodSizeInv = 1.0 / cLodSize;
		vec4 fSample = bicubic( sampler, uv, vec4( fLodSizeInv, fLodSize ), floor( lod ) );
		vec4 cSample = bicubic( sampler, uv, vec4( cLodSizeInv, cLodSize ), ceil( lod ) );
		return mix( fSample, cSample, fract( lod ) );
	}
	vec3 getVolumeTransmissionRay( const in vec3 n, const in vec3 v, const in float thickness, const in float ior, const in mat4 modelMatrix ) {
		vec3 refractionVector = refract( - v, normalize( n ), 1.0 / ior );
		vec3 modelScale;
		modelScale.x = length( vec3( modelMatrix[ 0 ].xyz ) );
		modelScale.y = length( vec3( modelMatrix[ 1 ].xyz ) );
		modelScale.z = length( vec3( modelMatrix[ 2 ].xyz ) );
		return normalize( refractionVector ) * thickness * modelScale;
	}
	float applyIorToRoughness( const in float roughness, const in float ior ) {
		return roughness * clamp( ior * 2.0 - 2.0, 0.0, 1.0 );
	}
	vec4 getTransmissionSample( const in vec2 fragCoord, const in float roughness, const in float ior ) {
		float lod = log2( transmissionSamplerSize.x ) * applyIorToRoughness( roughness, ior );
		return textureBicubic( transmissionSamplerMap, fragCoord.xy, lod );
	}
	vec3 volumeAttenuation( const in float transmissionDistance, const in vec3 attenuationColor, const in float attenuationDistance ) {
		if ( isinf( attenuationDistance ) ) {
			return vec3( 1.0 );
		} else {
			vec3 attenuationCoefficient = -log( attenuationColor ) / attenuationDistance;
			vec3 transmittance = exp( - attenuationCoefficient * transmissionDistance );			return transmittance;
		}
	}
	vec4 getIBLVolumeRefraction( const in vec3 n, const in vec3 v, const in float roughness, const in vec3 diffuseColor,
		const in vec3 specularColor, const in float specularF90, const in vec3 position, const in mat4 modelMatrix,
		const in mat4 viewMatrix, const in mat4 projMatrix, const in float dispersion, const in float ior, const in float thickness,
		const in vec3 attenuationColor, const in float attenuationDistance ) {
		vec4 transmittedLight;
		vec3 transmittance;
		#ifdef USE_DISPERSION
			float halfSpread = ( ior - 1.0 ) * 0.025 * dispersion;
			vec3 iors = vec3( ior - halfSpread, ior, ior + halfSpread );
			for ( int i = 0; i < 3; i ++ ) {
				vec3 transmissionRay = getVolumeTransmissionRay( n, v, thickness, iors[ i ], modelMatrix );
				vec3 refractedRayExit = position + transmissionRay;
				vec4 ndcPos = projMatrix * viewMatrix * vec4( refractedRayExit, 1.0 );
				vec2 refractionCoords = ndcPos.xy / ndcPos.w;
				refractionCoords += 1.0;
				refractionCoords /= 2.0;
				vec4 transmissionSample = getTransmissionSample( refractionCoords, roughness, iors[ i ] );
				transmittedLight[ i ] = transmissionSample[ i ];
				transmittedLight.a += transmissionSample.a;
				transmittance[ i ] = diffuseColor[ i ] * volumeAttenuation( length( transmissionRay ), attenuationColor, attenuationDistance )[ i ];
			}
			transmittedLight.a /= 3.0;
		#else
			vec3 transmissionRay = getVolumeTransmissionRay( n, v, thickness, ior, modelMatrix );
			vec3 refractedRayExit = position + transmissionRay;
			vec4 ndcPos = projMatrix * viewMatrix * vec4( refractedRayExit, 1.0 );
			vec2 refractionCoords = ndcPos.xy / ndcPos.w;
			refractionCoords += 1.0;
			refractionCoords /= 2.0;
			transmittedLight = getTransmissionSample( refractionCoords, roughness, ior );
			transmittance = diffuseColor * volumeAttenuation( length( transmissionRay ), attenuationColor, attenuationDistance );
		#endif
		vec3 attenuatedColor = transmittance * transmittedLight.rgb;
		vec3 F = EnvironmentBRDF( n, v, specularColor, specularF90, roughness );
		float transmittanceFactor = ( transmittance.r + transmittance.g + transmittance.b ) / 3.0;
		return vec4( ( 1.0 - F ) * attenuatedColor, 1.0 - ( 1.0 - transmittedLight.a ) * transmittanceFactor );
	}
#endif`,EE=`#if defined( USE_UV ) || defined( USE_ANISOTROPY )
	varying vec2 vUv;
#endif
#ifdef USE_MAP
	varying vec2 vMapUv;
#endif
#ifdef USE_ALPHAMAP
	varying vec2 vAlphaMapUv;
#endif
#ifdef USE_LIGHTMAP
	varying vec2 vLightMapUv;
#endif
#ifdef USE_AOMAP
	varying vec2 vAoMapUv;
#endif
#ifdef USE_BUMPMAP
	varying vec2 vBumpMapUv;
#endif
#ifdef USE_NORMALMAP
	varying vec2 vNormalMapUv;
#endif
#ifdef USE_EMISSIVEMAP
	varying vec2 vEmissiveMapUv;
#endif
#ifdef USE_METALNESSMAP
	varying vec2 vMetalnessMapUv;
#endif
#ifdef USE_ROUGHNESSMAP
	varying vec2 vRoughnessMapUv;
#endif
#ifdef USE_DIFFUSE_ROUGHNESSMAP
	varying vec2 vDiffuseRoughnessMapUv;
#endif
#ifdef USE_ANISOTROPYMAP
	varying vec2 vAnisotropyMapUv;
#endif
#ifdef USE_CLEARCOATMAP
	varying vec2 vClearcoatMapUv;
#endif
#ifdef USE_CLEARCOAT_NORMALMAP
	varying vec2 vClearcoatNormalMapUv;
#endif
#ifdef USE_CLEARCOAT_ROUGHNESSMAP
	varying vec2 vClearcoatRoughnessMapUv;
#endif
#ifdef USE_IRIDESCENCEMAP
	varying vec2 vIridescenceMapUv;
#endif
#ifdef USE_IRIDESCENCE_THICKNESSMAP
	varying vec2 vIridescenceThicknessMapUv;
#endif
#ifdef USE_SHEEN_COLORMAP
	varying vec2 vSheenColorMapUv;
#endif
#ifdef USE_SHEEN_ROUGHNESSMAP
	varying vec2 vSheenRoughnessMapUv;
#endif
#ifdef USE_SPECULARMAP
	varying vec2 vSpecularMapUv;
#endif
#ifdef USE_SPECULAR_COLORMAP
	varying vec2 vSpecularColorMapUv;
#endif
#ifdef USE_SPECULAR_INTENSITYMAP
	varying vec2 vSpecularIntensityMapUv;
#endif
#ifdef USE_TRANSMISSIONMAP
	uniform mat3 transmissionMapTransform;
	varying vec2 vTransmissionMapUv;
#endif
#ifdef USE_THICKNESSMAP
	uniform mat3 thicknessMapTransform;
	varying vec2 vThicknessMapUv;
#endif`,wE=`#if defined( USE_UV ) || defined( USE_ANISOTROPY )
	varying vec2 vUv;
#endif
#ifdef USE_MAP
	uniform mat3 mapTransform;
	varying vec2 vMapUv;
#endif
#ifdef USE_ALPHAMAP
	uniform mat3 alphaMapTransform;
	varying vec2 vAlphaMapUv;
#endif
#ifdef USE_LIGHTMAP
	uniform mat3 lightMapTransform;
	varying vec2 vLightMapUv;
#endif
#ifdef USE_AOMAP
	uniform mat3 aoMapTransform;
	varying vec2 vAoMapUv;
#endif
#ifdef USE_BUMPMAP
	uniform mat3 bumpMapTransform;
	varying vec2 vBumpMapUv;
#endif
#ifdef USE_NORMALMAP
	uniform mat3 normalMapTransform;
	varying vec2 vNormalMapUv;
#endif
#ifdef USE_DISPLACEMENTMAP
	uniform mat3 displacementMapTransform;
	varying vec2 vDisplacementMapUv;
#endif
#ifdef USE_EMISSIVEMAP
	uniform mat3 emissiveMapTransform;
	varying vec2 vEmissiveMapUv;
#endif
#ifdef USE_METALNESSMAP
	uniform mat3 metalnessMapTransform;
	varying vec2 vMetalnessMapUv;
#endif
#ifdef USE_ROUGHNESSMAP
	uniform mat3 roughnessMapTransform;
	varying vec2 vRoughnessMapUv;
#endif
#ifdef USE_DIFFUSE_ROUGHNESSMAP
	uniform mat3 diffuseRoughnessMapTransform;
	varying vec2 vDiffuseRoughnessMapUv;
#endif
#ifdef USE_ANISOTROPYMAP
	uniform mat3 anisotropyMapTransform;
	varying vec2 vAnisotropyMapUv;
#endif
#ifdef USE_CLEARCOATMAP
	uniform mat3 clearcoatMapTransform;
	varying vec2 vClearcoatMapUv;
#endif
#ifdef USE_CLEARCOAT_NORMALMAP
	uniform mat3 clearcoatNormalMapTransform;
	varying vec2 vClearcoatNormalMapUv;
#endif
#ifdef USE_CLEARCOAT_ROUGHNESSMAP
	uniform mat3 clearcoatRoughnessMapTransform;
	varying vec2 vClearcoatRoughnessMapUv;
#endif
#ifdef USE_SHEEN_COLORMAP
	uniform mat3 sheenColorMapTransform;
	varying vec2 vSheenColorMapUv;
#endif
#ifdef USE_SHEEN_ROUGHNESSMAP
	uniform mat3 sheenRoughnessMapTransform;
	varying vec2 vSheenRoughnessMapUv;
#endif
#ifdef USE_IRIDESCENCEMAP
	uniform mat3 iridescenceMapTransform;
	varying vec2 vIridescenceMapUv;
#endif
#ifdef USE_IRIDESCENCE_THICKNESSMAP
	uniform mat3 iridescenceThicknessMapTransform;
	varying vec2 vIridescenceThicknessMapUv;
#endif
#ifdef USE_SPECULARMAP
	uniform mat3 specularMapTransform;
	varying vec2 vSpecularMapUv;
#endif
#ifdef USE_SPECULAR_COLORMAP
	uniform mat3 specularColorMapTransform;
	varying vec2 vSpecularColorMapUv;
#endif
#ifdef USE_SPECULAR_INTENSITYMAP
	uniform mat3 specularIntensityMapTransform;
	varying vec2 vSpecularIntensityMapUv;
#endif
#ifdef USE_TRANSMISSIONMAP
	uniform mat3 transmissionMapTransform;
	varying vec2 vTransmissionMapUv;
#endif
#ifdef USE_THICKNESSMAP
	uniform mat3 thicknessMapTransform;
	varying vec2 vThicknessMapUv;
#endif`,TE=`#if defined( USE_UV ) || defined( USE_ANISOTROPY )
	vUv = vec3( uv, 1 ).xy;
#endif
#ifdef USE_MAP
	vMapUv = ( mapTransform * vec3( MAP_UV, 1 ) ).xy;
#endif
#ifdef USE_ALPHAMAP
	vAlphaMapUv = ( alphaMapTransform * vec3( ALPHAMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_LIGHTMAP
	vLightMapUv = ( lightMapTransform * vec3( LIGHTMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_AOMAP
	vAoMapUv = ( aoMapTransform * vec3( AOMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_BUMPMAP
	vBumpMapUv = ( bumpMapTransform * vec3( BUMPMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_NORMALMAP
	vNormalMapUv = ( normalMapTransform * vec3( NORMALMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_DISPLACEMENTMAP
	vDisplacementMapUv = ( displacementMapTransform * vec3( DISPLACEMENTMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_EMISSIVEMAP
	vEmissiveMapUv = ( emissiveMapTransform * vec3( EMISSIVEMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_METALNESSMAP
	vMetalnessMapUv = ( metalnessMapTransform * vec3( METALNESSMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_ROUGHNESSMAP
	vRoughnessMapUv = ( roughnessMapTransform * vec3( ROUGHNESSMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_DIFFUSE_ROUGHNESSMAP
	vDiffuseRoughnessMapUv = ( diffuseRoughnessMapTransform * vec3( DIFFUSE_ROUGHNESSMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_ANISOTROPYMAP
	vAnisotropyMapUv = ( anisotropyMapTransform * vec3( ANISOTROPYMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_CLEARCOATMAP
	vClearcoatMapUv = ( clearcoatMapTransform * vec3( CLEARCOATMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_CLEARCOAT_NORMALMAP
	vClearcoatNormalMapUv = ( clearcoatNormalMapTransform * vec3( CLEARCOAT_NORMALMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_CLEARCOAT_ROUGHNESSMAP
	vClearcoatRoughnessMapUv = ( clearcoatRoughnessMapTransform * vec3( CLEARCOAT_ROUGHNESSMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_IRIDESCENCEMAP
	vIridescenceMapUv = ( iridescenceMapTransform * vec3( IRIDESCENCEMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_IRIDESCENCE_THICKNESSMAP
	vIridescenceThicknessMapUv = ( iridescenceThicknessMapTransform * vec3( IRIDESCENCE_THICKNESSMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_SHEEN_COLORMAP
	vSheenColorMapUv = ( sheenColorMapTransform * vec3( SHEEN_COLORMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_SHEEN_ROUGHNESSMAP
	vSheenRoughnessMapUv = ( sheenRoughnessMapTransform * vec3( SHEEN_ROUGHNESSMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_SPECULARMAP
	vSpecularMapUv = ( specularMapTransform * vec3( SPECULARMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_SPECULAR_COLORMAP
	vSpecularColorMapUv = ( specularColorMapTransform * vec3( SPECULAR_COLORMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_SPECULAR_INTENSITYMAP
	vSpecularIntensityMapUv = ( specularIntensityMapTransform * vec3( SPECULAR_INTENSITYMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_TRANSMISSIONMAP
	vTransmissionMapUv = ( transmissionMapTransform * vec3( TRANSMISSIONMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_THICKNESSMAP
	vThicknessMapUv = ( thicknessMapTransform * vec3( THICKNESSMAP_UV, 1 ) ).xy;
#endif`,AE=`#if defined( USE_ENVMAP ) || defined( DISTANCE ) || defined ( USE_SHADOWMAP ) || defined ( USE_TRANSMISSION ) || NUM_SPOT_LIGHT_COORDS > 0
	vec4 worldPosition = vec4( transformed, 1.0 );
	#ifdef USE_BATCHING
		worldPosition = batchingMatrix * worldPosition;
	#endif
	#ifdef USE_INSTANCING
		worldPosition = instanceMatrix * worldPosition;
	#endif
	worldPosition = modelMatrix * worldPosition;
#endif`;const RE=`varying vec2 vUv;
uniform mat3 uvTransform;
void main() {
	vUv = ( uvTransform * vec3( uv, 1 ) ).xy;
	gl_Position = vec4( position.xy, 1.0, 1.0 );
}`,CE=`uniform sampler2D t2D;
uniform float backgroundIntensity;
varying vec2 vUv;
void main() {
	vec4 texColor = texture2D( t2D, vUv );
	#ifdef DECODE_VIDEO_TEXTURE
		texColor = vec4( mix( pow( texColor.rgb * 0.9478672986 + vec3( 0.0521327014 ), vec3( 2.4 ) ), texColor.rgb * 0.0773993808, vec3( lessThanEqual( texColor.rgb, vec3( 0.04045 ) ) ) ), texColor.w );
	#endif
	texColor.rgb *= backgroundIntensity;
	gl_FragColor = texColor;
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
}`,PE=`varying vec3 vWorldDirection;
#include <common>
void main() {
	vWorldDirection = transformDirection( position, modelMatrix );
	#include <begin_vertex>
	#include <project_vertex>
	gl_Position.z = gl_Position.w;
}`,LE=`uniform float backgroundBlurriness;
uniform float backgroundIntensity;
uniform mat3 backgroundRotation;
varying vec3 vWorldDirection;
#include <envmap_common_pars_fragment>
void main() {
	#ifdef ENVMAP_TYPE_PMREM
		vec4 texColor = textureLod( envMap, backgroundRotation * vWorldDirection, roughnessToMip( backgroundBlurriness ) );
	#else
		vec4 texColor = textureCube( envMap, backgroundRotation * vWorldDirection );
	#endif
	texColor.rgb *= backgroundIntensity;
	gl_FragColor = texColor;
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
}`,DE=`varying vec3 vWorldDirection;
#include <common>
void main() {
	vWorldDirection = transformDirection( position, modelMatrix );
	#include <begin_vertex>
	#include <project_vertex>
	gl_Position.z = gl_Position.w;
}`,IE=`uniform samplerCube tCube;
uniform float tFlip;
uniform float opacity;
varying vec3 vWorldDirection;
void main() {
	vec4 texColor = textureCube( tCube, vec3( tFlip * vWorldDirection.x, vWorldDirection.yz ) );
	gl_FragColor = texColor;
	gl_FragColor.a *= opacity;
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
}`,NE=`#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
varying vec2 vHighPrecisionZW;
void main() {
	#include <uv_vertex>
	#include <batching_vertex>
	#include <skinbase_vertex>
	#include <morphinstance_vertex>
	#ifdef USE_DISPLACEMENTMAP
		#include <beginnormal_vertex>
		#include <morphnormal_vertex>
		#include <skinnormal_vertex>
	#endif
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	vHighPrecisionZW = gl_Position.zw;
}`,UE=`#if DEPTH_PACKING == 3200
	uniform float opacity;
#endif
#include <common>
#include <packing>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
varying vec2 vHighPrecisionZW;
void main() {
	vec4 diffuseColor = vec4( 1.0 );
	#include <clipping_planes_fragment>
	#if DEPTH_PACKING == 3200
		diffuseColor.a = opacity;
	#endif
	#include <map_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <logdepthbuf_fragment>
	#ifdef USE_REVERSED_DEPTH_BUFFER
		float fragCoordZ = vHighPrecisionZW[ 0 ] / vHighPrecisionZW[ 1 ];
	#else
		float fragCoordZ = 0.5 * vHighPrecisionZW[ 0 ] / vHighPrecisionZW[ 1 ] + 0.5;
	#endif
	#if DEPTH_PACKING == 3200
		gl_FragColor = vec4( vec3( 1.0 - fragCoordZ ), opacity );
	#elif DEPTH_PACKING == 3201
		gl_FragColor = packDepthToRGBA( fragCoordZ );
	#elif DEPTH_PACKING == 3202
		gl_FragColor = vec4( packDepthToRGB( fragCoordZ ), 1.0 );
	#elif DEPTH_PACKING == 3203
		gl_FragColor = vec4( packDepthToRG( fragCoordZ ), 0.0, 1.0 );
	#endif
}`,FE=`#define DISTANCE
varying vec3 vWorldPosition;
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <batching_vertex>
	#include <skinbase_vertex>
	#include <morphinstance_vertex>
	#ifdef USE_DISPLACEMENTMAP
		#include <beginnormal_vertex>
		#include <morphnormal_vertex>
		#include <skinnormal_vertex>
	#endif
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <worldpos_vertex>
	#include <clipping_planes_vertex>
	vWorldPosition = worldPosition.xyz;
}`,OE=`#define DISTANCE
uniform vec3 referencePosition;
uniform float nearDistance;
uniform float farDistance;
varying vec3 vWorldPosition;
#include <common>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( 1.0 );
	#include <clipping_planes_fragment>
	#include <map_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	float dist = length( vWorldPosition - referencePosition );
	dist = ( dist - nearDistance ) / ( farDistance - nearDistance );
	dist = saturate( dist );
	gl_FragColor = vec4( dist, 0.0, 0.0, 1.0 );
}`,kE=`varying vec3 vWorldDirection;
#include <common>
void main() {
	vWorldDirection = transformDirection( position, modelMatrix );
	#include <begin_vertex>
	#include <project_vertex>
}`,BE=`uniform sampler2D tEquirect;
varying vec3 vWorldDirection;
#include <common>
void main() {
	vec3 direction = normalize( vWorldDirection );
	vec2 sampleUV = equirectUv( direction );
	gl_FragColor = texture2D( tEquirect, sampleUV );
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
}`,zE=`uniform float scale;
attribute float lineDistance;
varying float vLineDistance;
#include <common>
#include <uv_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <morphtarget_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	vLineDistance = scale * lineDistance;
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	#include <fog_vertex>
}`,HE=`uniform vec3 diffuse;
uniform float opacity;
uniform float dashSize;
uniform float totalSize;
varying float vLineDistance;
#include <common>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <fog_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	if ( mod( vLineDistance, totalSize ) > dashSize ) {
		discard;
	}
	vec3 outgoingLight = vec3( 0.0 );
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	outgoingLight = diffuseColor.rgb;
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
}`,GE=`#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <envmap_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <batching_vertex>
	#if defined ( USE_ENVMAP ) || defined ( USE_SKINNING )
		#include <beginnormal_vertex>
		#include <morphnormal_vertex>
		#include <skinbase_vertex>
		#include <skinnormal_vertex>
		#include <defaultnormal_vertex>
	#endif
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	#include <worldpos_vertex>
	#include <envmap_vertex>
	#include <fog_vertex>
}`,VE=`uniform vec3 diffuse;
uniform float opacity;
#ifndef FLAT_SHADED
	varying vec3 vNormal;
#endif
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <aomap_pars_fragment>
#include <lightmap_pars_fragment>
#include <envmap_common_pars_fragment>
#include <envmap_pars_fragment>
#include <fog_pars_fragment>
#include <specularmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <specularmap_fragment>
	ReflectedLight reflectedLight = ReflectedLight( vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ) );
	#ifdef USE_LIGHTMAP
		vec4 lightMapTexel = texture2D( lightMap, vLightMapUv );
		reflectedLight.indirectDiffuse += lightMapTexel.rgb * lightMapIntensity * RECIPROCAL_PI;
	#else
		reflectedLight.indirectDiffuse += vec3( 1.0 );
	#endif
	#include <aomap_fragment>
	reflectedLight.indirectDiffuse *= diffuseColor.rgb;
	vec3 outgoingLight = reflectedLight.indirectDiffuse;
	#include <envmap_fragment>
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	#include <dithering_fragment>
}`,WE=`#define LAMBERT
varying vec3 vViewPosition;
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <envmap_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <shadowmap_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <normal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	vViewPosition = - mvPosition.xyz;
	#include <worldpos_vertex>
	#include <envmap_vertex>
	#include <shadowmap_vertex>
	#include <fog_vertex>
}`,XE=`#define LAMBERT
uniform vec3 diffuse;
uniform vec3 emissive;
uniform float opacity;
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <aomap_pars_fragment>
#include <lightmap_pars_fragment>
#include <emissivemap_pars_fragment>
#include <envmap_common_pars_fragment>
#include <envmap_pars_fragment>
#include <envmap_physical_pars_fragment>
#include <fog_pars_fragment>
#include <bsdfs>
#include <lights_pars_begin>
#include <normal_pars_fragment>
#include <lights_lambert_pars_fragment>
#include <shadowmap_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <specularmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	ReflectedLight reflectedLight = ReflectedLight( vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ) );
	vec3 totalEmissiveRadiance = emissive;
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <specularmap_fragment>
	#include <normal_fragment_begin>
	#include <normal_fragment_maps>
	#include <emissivemap_fragment>
	#include <lights_lambert_fragment>
	#include <lights_fragment_begin>
	#include <lights_fragment_maps>
	#include <lights_fragment_end>
	#include <aomap_fragment>
	vec3 outgoingLight = reflectedLight.directDiffuse + reflectedLight.indirectDiffuse + totalEmissiveRadiance;
	#include <envmap_fragment>
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	#include <dithering_fragment>
}`,qE=`#define MATCAP
varying vec3 vViewPosition;
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <color_pars_vertex>
#include <displacementmap_pars_vertex>
#include <fog_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <normal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	#include <fog_vertex>
	vViewPosition = - mvPosition.xyz;
}`,YE=`#define MATCAP
uniform vec3 diffuse;
uniform float opacity;
uniform sampler2D matcap;
varying vec3 vViewPosition;
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <fog_pars_fragment>
#include <normal_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <normal_fragment_begin>
	#include <normal_fragment_maps>
	vec3 viewDir = normalize( vViewPosition );
	vec3 x = normalize( vec3( viewDir.z, 0.0, - viewDir.x ) );
	vec3 y = cross( viewDir, x );
	vec2 uv = vec2( dot( x, normal ), dot( y, normal ) ) * 0.495 + 0.5;
	#ifdef USE_MATCAP
		vec4 matcapColor = texture2D( matcap, uv );
	#else
		vec4 matcapColor = vec4( vec3( mix( 0.2, 0.8, uv.y ) ), 1.0 );
	#endif
	vec3 outgoingLight = diffuseColor.rgb * matcapColor.rgb;
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	#include <dithering_fragment>
}`,$E=`#define NORMAL
#if defined( FLAT_SHADED ) || defined( USE_BUMPMAP ) || defined( USE_NORMALMAP_TANGENTSPACE )
	varying vec3 vViewPosition;
#endif
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphinstance_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <normal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
#if defined( FLAT_SHADED ) || defined( USE_BUMPMAP ) || defined( USE_NORMALMAP_TANGENTSPACE )
	vViewPosition = - mvPosition.xyz;
#endif
}`,KE=`#define NORMAL
uniform float opacity;
#if defined( FLAT_SHADED ) || defined( USE_BUMPMAP ) || defined( USE_NORMALMAP_TANGENTSPACE )
	varying vec3 vViewPosition;
#endif
#include <uv_pars_fragment>
#include <normal_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( 0.0, 0.0, 0.0, opacity );
	#include <clipping_planes_fragment>
	#include <logdepthbuf_fragment>
	#include <normal_fragment_begin>
	#include <normal_fragment_maps>
	gl_FragColor = vec4( normalize( normal ) * 0.5 + 0.5, diffuseColor.a );
	#ifdef OPAQUE
		gl_FragColor.a = 1.0;
	#endif
}`,ZE=`#define PHONG
varying vec3 vViewPosition;
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <envmap_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <shadowmap_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphcolor_vertex>
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphinstance_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <normal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	vViewPosition = - mvPosition.xyz;
	#include <worldpos_vertex>
	#include <envmap_vertex>
	#include <shadowmap_vertex>
	#include <fog_vertex>
}`,jE=`#define PHONG
uniform vec3 diffuse;
uniform vec3 emissive;
uniform vec3 specular;
uniform float shininess;
uniform float opacity;
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <aomap_pars_fragment>
#include <lightmap_pars_fragment>
#include <emissivemap_pars_fragment>
#include <envmap_common_pars_fragment>
#include <envmap_pars_fragment>
#include <envmap_physical_pars_fragment>
#include <fog_pars_fragment>
#include <bsdfs>
#include <lights_pars_begin>
#include <normal_pars_fragment>
#include <lights_phong_pars_fragment>
#include <shadowmap_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <specularmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	ReflectedLight reflectedLight = ReflectedLight( vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ) );
	vec3 totalEmissiveRadiance = emissive;
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <specularmap_fragment>
	#include <normal_fragment_begin>
	#include <normal_fragment_maps>
	#include <emissivemap_fragment>
	#include <lights_phong_fragment>
	#include <lights_fragment_begin>
	#include <lights_fragment_maps>
	#include <lights_fragment_end>
	#include <aomap_fragment>
	vec3 outgoingLight = reflectedLight.directDiffuse + reflectedLight.indirectDiffuse + reflectedLight.directSpecular + reflectedLight.indirectSpecular + totalEmissiveRadiance;
	#include <envmap_fragment>
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	#include <dithering_fragment>
}`,JE=`#define STANDARD
varying vec3 vViewPosition;
#ifdef USE_TRANSMISSION
	varying vec3 vWorldPosition;
#endif
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <shadowmap_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <normal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	vViewPosition = - mvPosition.xyz;
	#include <worldpos_vertex>
	#include <shadowmap_vertex>
	#include <fog_vertex>
#ifdef USE_TRANSMISSION
	vWorldPosition = worldPosition.xyz;
#endif
}`,QE=`#define STANDARD
#ifdef PHYSICAL
	#define IOR
	#define USE_SPECULAR
#endif
uniform vec3 diffuse;
uniform vec3 emissive;
uniform float roughness;
uniform float metalness;
uniform float opacity;
#ifdef IOR
	uniform float ior;
#endif
#ifdef USE_SPECULAR
	uniform float specularIntensity;
	uniform vec3 specularColor;
	#ifdef USE_SPECULAR_COLORMAP
		uniform sampler2D specularColorMap;
	#endif
	#ifdef USE_SPECULAR_INTENSITYMAP
		uniform sampler2D specularIntensityMap;
	#endif
#endif
#ifdef USE_CLEARCOAT
	uniform float clearcoat;
	uniform float clearcoatRoughness;
#endif
#ifdef USE_DIFFUSE_ROUGHNESS
	uniform float diffuseRoughness;
	#ifdef USE_DIFFUSE_ROUGHNESSMAP
		uniform sampler2D diffuseRoughnessMap;
	#endif
#endif
#ifdef USE_DISPERSION
	uniform float dispersion;
#endif
#ifdef USE_RETROREFLECTION
	uniform float retroreflectivity;
#endif
#ifdef USE_IRIDESCENCE
	uniform float iridescence;
	uniform float iridescenceIOR;
	uniform float iridescenceThicknessMinimum;
	uniform float iridescenceThicknessMaximum;
#endif
#ifdef USE_SHEEN
	uniform vec3 sheenColor;
	uniform float sheenRoughness;
	#ifdef USE_SHEEN_COLORMAP
		uniform sampler2D sheenColorMap;
	#endif
	#ifdef USE_SHEEN_ROUGHNESSMAP
		uniform sampler2D sheenRoughnessMap;
	#endif
#endif
#ifdef USE_ANISOTROPY
	uniform vec2 anisotropyVector;
	#ifdef USE_ANISOTROPYMAP
		uniform sampler2D anisotropyMap;
	#endif
#endif
varying vec3 vViewPosition;
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <aomap_pars_fragment>
#include <lightmap_pars_fragment>
#include <emissivemap_pars_fragment>
#include <iridescence_fragment>
#include <envmap_common_pars_fragment>
#include <envmap_physical_pars_fragment>
#include <fog_pars_fragment>
#include <lights_pars_begin>
#include <normal_pars_fragment>
#include <lights_physical_pars_fragment>
#include <transmission_pars_fragment>
#include <shadowmap_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <clearcoat_pars_fragment>
#include <iridescence_pars_fragment>
#include <roughnessmap_pars_fragment>
#include <metalnessmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	ReflectedLight reflectedLight = ReflectedLight( vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ) );
	vec3 totalEmissiveRadiance = emissive;
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <roughnessmap_fragment>
	#include <metalnessmap_fragment>
	#include <normal_fragment_begin>
	#include <normal_fragment_maps>
	#include <clearcoat_normal_fragment_begin>
	#include <clearcoat_normal_fragment_maps>
	#include <emissivemap_fragment>
	#include <lights_physical_fragment>
	#include <lights_fragment_begin>
	#include <lights_fragment_maps>
	#include <lights_fragment_end>
	#include <aomap_fragment>
	vec3 totalDiffuse = reflectedLight.directDiffuse + reflectedLight.indirectDiffuse;
	vec3 totalSpecular = reflectedLight.directSpecular + reflectedLight.indirectSpecular;
	#include <transmission_fragment>
	vec3 outgoingLight = totalDiffuse + totalSpecular + totalEmissiveRadiance;
	#ifdef USE_SHEEN
 
		outgoingLight = outgoingLight + sheenSpecularDirect + sheenSpecularIndirect;
 
 	#endif
	#ifdef USE_CLEARCOAT
		float dotNVcc = saturate( dot( geometryClearcoatNormal, geometryViewDir ) );
		vec3 Fcc = F_Schlick( material.clearcoatF0, material.clearcoatF90, dotNVcc );
		outgoingLight = outgoingLight * ( 1.0 - material.clearcoat * Fcc ) + ( clearcoatSpecularDirect + clearcoatSpecularIndirect ) * material.clearcoat;
	#endif
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	#include <dithering_fragment>
}`,ew=`#define TOON
varying vec3 vViewPosition;
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <shadowmap_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <normal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	vViewPosition = - mvPosition.xyz;
	#include <worldpos_vertex>
	#include <shadowmap_vertex>
	#include <fog_vertex>
}`,tw=`#define TOON
uniform vec3 diffuse;
uniform vec3 emissive;
uniform float opacity;
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <aomap_pars_fragment>
#include <lightmap_pars_fragment>
#include <emissivemap_pars_fragment>
#include <gradientmap_pars_fragment>
#include <fog_pars_fragment>
#include <bsdfs>
#include <lights_pars_begin>
#include <normal_pars_fragment>
#include <lights_toon_pars_fragment>
#include <shadowmap_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	ReflectedLight reflectedLight = ReflectedLight( vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ) );
	vec3 totalEmissiveRadiance = emissive;
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <normal_fragment_begin>
	#include <normal_fragment_maps>
	#include <emissivemap_fragment>
	#include <lights_toon_fragment>
	#include <lights_fragment_begin>
	#include <lights_fragment_maps>
	#include <lights_fragment_end>
	#include <aomap_fragment>
	vec3 outgoingLight = reflectedLight.directDiffuse + reflectedLight.indirectDiffuse + totalEmissiveRadiance;
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	#include <dithering_fragment>
}`,nw=`uniform float size;
uniform float scale;
#include <common>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <morphtarget_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
#ifdef USE_POINTS_UV
	varying vec2 vUv;
	uniform mat3 uvTransform;
#endif
void main() {
	#ifdef USE_POINTS_UV
		vUv = ( uvTransform * vec3( uv, 1 ) ).xy;
	#endif
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <project_vertex>
	gl_PointSize = size;
	#ifdef USE_SIZEATTENUATION
		bool isPerspective = isPerspectiveMatrix( projectionMatrix );
		if ( isPerspective ) gl_PointSize *= ( scale / - mvPosition.z );
	#endif
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	#include <worldpos_vertex>
	#include <fog_vertex>
}`,iw=`uniform vec3 diffuse;
uniform float opacity;
#include <common>
#include <color_pars_fragment>
#include <map_particle_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <fog_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	vec3 outgoingLight = vec3( 0.0 );
	#include <logdepthbuf_fragment>
	#include <map_particle_fragment>
	#include <color_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	outgoingLight = diffuseColor.rgb;
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
}`,rw=`#include <common>
#include <batching_pars_vertex>
#include <fog_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <shadowmap_pars_vertex>
void main() {
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphinstance_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <worldpos_vertex>
	#include <shadowmap_vertex>
	#include <fog_vertex>
}`,sw=`uniform vec3 color;
uniform float opacity;
#include <common>
#include <fog_pars_fragment>
#include <bsdfs>
#include <lights_pars_begin>
#include <logdepthbuf_pars_fragment>
#include <shadowmap_pars_fragment>
#include <shadowmask_pars_fragment>
void main() {
	#include <logdepthbuf_fragment>
	gl_FragColor = vec4( color, opacity * ( 1.0 - getShadowMask() ) );
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
}`,ow=`uniform float rotation;
uniform vec2 center;
#include <common>
#include <uv_pars_vertex>
#include <fog_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	vec4 mvPosition = modelViewMatrix[ 3 ];
	vec2 scale = vec2( length( modelMatrix[ 0 ].xyz ), length( modelMatrix[ 1 ].xyz ) );
	#ifndef USE_SIZEATTENUATION
		bool isPerspective = isPerspectiveMatrix( projectionMatrix );
		if ( isPerspective ) scale *= - mvPosition.z;
	#endif
	vec2 alignedPosition = ( position.xy - ( center - vec2( 0.5 ) ) ) * scale;
	vec2 rotatedPosition;
	rotatedPosition.x = cos( rotation ) * alignedPosition.x - sin( rotation ) * alignedPosition.y;
	rotatedPosition.y = sin( rotation ) * alignedPosition.x + cos( rotation ) * alignedPosition.y;
	mvPosition.xy += rotatedPosition;
	gl_Position = projectionMatrix * mvPosition;
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	#include <fog_vertex>
}`,aw=`uniform vec3 diffuse;
uniform float opacity;
#include <common>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <fog_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	vec3 outgoingLight = vec3( 0.0 );
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	outgoingLight = diffuseColor.rgb;
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
}`,ut={alphahash_fragment:CM,alphahash_pars_fragment:PM,alphamap_fragment:LM,alphamap_pars_fragment:DM,alphatest_fragment:IM,alphatest_pars_fragment:NM,aomap_fragment:UM,aomap_pars_fragment:FM,batching_pars_vertex:OM,batching_vertex:kM,begin_vertex:BM,beginnormal_vertex:zM,bsdfs:HM,iridescence_fragment:GM,bumpmap_pars_fragment:VM,clipping_planes_fragment:WM,clipping_planes_pars_fragment:XM,clipping_planes_pars_vertex:qM,clipping_planes_vertex:YM,color_fragment:$M,color_pars_fragment:KM,color_pars_vertex:ZM,color_vertex:jM,common:JM,defaultnormal_vertex:QM,displacementmap_pars_vertex:eb,displacementmap_vertex:tb,emissivemap_fragment:nb,emissivemap_pars_fragment:ib,colorspace_fragment:rb,colorspace_pars_fragment:sb,envmap_fragment:ob,envmap_common_pars_fragment:ab,envmap_pars_fragment:lb,envmap_pars_vertex:cb,envmap_physical_pars_fragment:yb,envmap_vertex:ub,fog_vertex:hb,fog_pars_vertex:fb,fog_fragment:db,fog_pars_fragment:pb,gradientmap_pars_fragment:mb,lightmap_pars_fragment:gb,lights_lambert_fragment:_b,lights_lambert_pars_fragment:vb,lights_pars_begin:xb,lights_toon_fragment:Sb,lights_toon_pars_fragment:Mb,lights_phong_fragment:bb,lights_phong_pars_fragment:Eb,lights_physical_fragment:wb,lights_physical_pars_fragment:Tb,lights_fragment_begin:Ab,lights_fragment_maps:Rb,lights_fragment_end:Cb,lightprobes_pars_fragment:Pb,logdepthbuf_fragment:Lb,logdepthbuf_pars_fragment:Db,logdepthbuf_pars_vertex:Ib,logdepthbuf_vertex:Nb,map_fragment:Ub,map_pars_fragment:Fb,map_particle_fragment:Ob,map_particle_pars_fragment:kb,metalnessmap_fragment:Bb,metalnessmap_pars_fragment:zb,morphinstance_vertex:Hb,morphcolor_vertex:Gb,morphnormal_vertex:Vb,morphtarget_pars_vertex:Wb,morphtarget_vertex:Xb,normal_fragment_begin:qb,normal_fragment_maps:Yb,normal_pars_fragment:$b,normal_pars_vertex:Kb,normal_vertex:Zb,normalmap_pars_fragment:jb,clearcoat_normal_fragment_begin:Jb,clearcoat_normal_fragment_maps:Qb,clearcoat_pars_fragment:eE,iridescence_pars_fragment:tE,opaque_fragment:nE,packing:iE,premultiplied_alpha_fragment:rE,project_vertex:sE,dithering_fragment:oE,dithering_pars_fragment:aE,roughnessmap_fragment:lE,roughnessmap_pars_fragment:cE,shadowmap_pars_fragment:uE,shadowmap_pars_vertex:hE,shadowmap_vertex:fE,shadowmask_pars_fragment:dE,skinbase_vertex:pE,skinning_pars_vertex:mE,skinning_vertex:gE,skinnormal_vertex:_E,specularmap_fragment:vE,specularmap_pars_fragment:xE,tonemapping_fragment:yE,tonemapping_pars_fragment:SE,transmission_fragment:ME,transmission_pars_fragment:bE,uv_pars_fragment:EE,uv_pars_vertex:wE,uv_vertex:TE,worldpos_vertex:AE,background_vert:RE,background_frag:CE,backgroundCube_vert:PE,backgroundCube_frag:LE,cube_vert:DE,cube_frag:IE,depth_vert:NE,depth_frag:UE,distance_vert:FE,distance_frag:OE,equirect_vert:kE,equirect_frag:BE,linedashed_vert:zE,linedashed_frag:HE,meshbasic_vert:GE,meshbasic_frag:VE,meshlambert_vert:WE,meshlambert_frag:XE,meshmatcap_vert:qE,meshmatcap_frag:YE,meshnormal_vert:$E,meshnormal_frag:KE,meshphong_vert:ZE,meshphong_frag:jE,meshphysical_vert:JE,meshphysical_frag:QE,meshtoon_vert:ew,meshtoon_frag:tw,points_vert:nw,points_frag:iw,shadow_vert:rw,shadow_frag:sw,sprite_vert:ow,sprite_frag:aw},De={common:{diffuse:{value:new ht(16777215)},opacity:{value:1},map:{value:null},mapTransform:{value:new at},alphaMap:{value:null},alphaMapTransform:{value:new at},alphaTest:{value:0}},specularmap:{specularMap:{value:null},specularMapTransform:{value:new at}},envmap:{envMap:{value:null},envMapRotation:{value:new at},reflectivity:{value:1},ior:{value:1.5},refractionRatio:{value:.98},dfgLUT:{value:null}},aomap:{aoMap:{value:null},aoMapIntensity:{value:1},aoMapTransform:{value:new at}},lightmap:{lightMap:{value:null},lightMapIntensity:{value:1},lightMapTransform:{value:new at}},bumpmap:{bumpMap:{value:null},bumpMapTransform:{value:new at},bumpScale:{value:1}},normalmap:{normalMap:{value:null},normalMapTransform:{value:new at},normalScale:{value:new nt(1,1)}},displacementmap:{displacementMap:{value:null},displacementMapTransform:{value:new at},displacementScale:{value:1},displacementBias:{value:0}},emissivemap:{emissiveMap:{value:null},emissiveMapTransform:{value:new at}},metalnessmap:{metalnessMap:{value:null},metalnessMapTransform:{value:new at}},roughnessmap:{roughnessMap:{value:null},roughnessMapTransform:{value:new at}},gradientmap:{gradientMap:{value:null}},fog:{fogDensity:{value:25e-5},fogNear:{value:1},fogFar:{value:2e3},fogColor:{value:new ht(16777215)}},lights:{ambientLightColor:{value:[]},lightProbe:{value:[]},sunLights:{value:[],properties:{direction:{},color:{}}},sunLightShadows:{value:[],properties:{shadowIntensity:1,shadowBias:{},shadowNormalBias:{},shadowRadius:{},shadowMapSize:{}}},sunShadowMatrix:{value:[]},sunShadowCascade:{value:[]},directionalLights:{value:[],properties:{direction:{},color:{}}},directionalLightShadows:{value:[],properties:{shadowIntensity:1,shadowBias:{},shadowNormalBias:{},shadowRadius:{},shadowMapSize:{}}},directionalShadowMatrix:{value:[]},spotLights:{value:[],properties:{color:{},position:{},direction:{},distance:{},coneCos:{},penumbraCos:{},decay:{}}},spotLightShadows:{value:[],properties:{shadowIntensity:1,shadowBias:{},shadowNormalBias:{},shadowRadius:{},shadowMapSize:{}}},spotLightMap:{value:[]},spotLightMatrix:{value:[]},pointLights:{value:[],properties:{color:{},position:{},decay:{},distance:{}}},pointLightShadows:{value:[],properties:{shadowIntensity:1,shadowBias:{},shadowNormalBias:{},shadowRadius:{},shadowMapSize:{},shadowCameraNear:{},shadowCameraFar:{}}},pointShadowMatrix:{value:[]},hemisphereLights:{value:[],properties:{direction:{},skyColor:{},groundColor:{}}},rectAreaLights:{value:[],properties:{color:{},position:{},width:{},height:{}}},ltc_1:{value:null},ltc_2:{value:null},probesSH:{value:[]},probesMin:{value:[]},probesMax:{value:[]},probesResolution:{value:[]}},points:{diffuse:{value:new ht(16777215)},opacity:{value:1},size:{value:1},scale:{value:1},map:{value:null},alphaMap:{value:null},alphaMapTransform:{value:new at},alphaTest:{value:0},uvTransform:{value:new at}},sprite:{diffuse:{value:new ht(16777215)},opacity:{value:1},center:{value:new nt(.5,.5)},rotation:{value:0},map:{value:null},mapTransform:{value:new at},alphaMap:{value:null},alphaMapTransform:{value:new at},alphaTest:{value:0}}},ai={basic:{uniforms:ei([De.common,De.specularmap,De.envmap,De.aomap,De.lightmap,De.fog]),vertexShader:ut.meshbasic_vert,fragmentShader:ut.meshbasic_frag},lambert:{uniforms:ei([De.common,De.specularmap,De.envmap,De.aomap,De.lightmap,De.emissivemap,De.bumpmap,De.normalmap,De.displacementmap,De.fog,De.lights,{emissive:{value:new ht(0)},envMapIntensity:{value:1}}]),vertexShader:ut.meshlambert_vert,fragmentShader:ut.meshlambert_frag},phong:{uniforms:ei([De.common,De.specularmap,De.envmap,De.aomap,De.lightmap,De.emissivemap,De.bumpmap,De.normalmap,De.displacementmap,De.fog,De.lights,{emissive:{value:new ht(0)},specular:{value:new ht(1118481)},shininess:{value:30},envMapIntensity:{value:1}}]),vertexShader:ut.meshphong_vert,fragmentShader:ut.meshphong_frag},standard:{uniforms:ei([De.common,De.envmap,De.aomap,De.lightmap,De.emissivemap,De.bumpmap,De.normalmap,De.displacementmap,De.roughnessmap,De.metalnessmap,De.fog,De.lights,{emissive:{value:new ht(0)},roughness:{value:1},metalness:{value:0},envMapIntensity:{value:1}}]),vertexShader:ut.meshphysical_vert,fragmentShader:ut.meshphysical_frag},toon:{uniforms:ei([De.common,De.aomap,De.lightmap,De.emissivemap,De.bumpmap,De.normalmap,De.displacementmap,De.gradientmap,De.fog,De.lights,{emissive:{value:new ht(0)}}]),vertexShader:ut.meshtoon_vert,fragmentShader:ut.meshtoon_frag},matcap:{uniforms:ei([De.common,De.bumpmap,De.normalmap,De.displacementmap,De.fog,{matcap:{value:null}}]),vertexShader:ut.meshmatcap_vert,fragmentShader:ut.meshmatcap_frag},points:{uniforms:ei([De.points,De.fog]),vertexShader:ut.points_vert,fragmentShader:ut.points_frag},dashed:{uniforms:ei([De.common,De.fog,{scale:{value:1},dashSize:{value:1},totalSize:{value:2}}]),vertexShader:ut.linedashed_vert,fragmentShader:ut.linedashed_frag},depth:{uniforms:ei([De.common,De.displacementmap]),vertexShader:ut.depth_vert,fragmentShader:ut.depth_frag},normal:{uniforms:ei([De.common,De.bumpmap,De.normalmap,De.displacementmap,{opacity:{value:1}}]),vertexShader:ut.meshnormal_vert,fragmentShader:ut.meshnormal_frag},sprite:{uniforms:ei([De.sprite,De.fog]),vertexShader:ut.sprite_vert,fragmentShader:ut.sprite_frag},background:{uniforms:{uvTransform:{value:new at},t2D:{value:null},backgroundIntensity:{value:1}},vertexShader:ut.background_vert,fragmentShader:ut.background_frag},backgroundCube:{uniforms:{envMap:{value:null},backgroundBlurriness:{value:0},backgroundIntensity:{value:1},backgroundRotation:{value:new at}},vertexShader:ut.backgroundCube_vert,fragmentShader:ut.backgroundCube_frag},cube:{uniforms:{tCube:{value:null},tFlip:{value:-1},opacity:{value:1}},vertexShader:ut.cube_vert,fragmentShader:ut.cube_frag},equirect:{uniforms:{tEquirect:{value:null}},vertexShader:ut.equirect_vert,fragmentShader:ut.equirect_frag},distance:{uniforms:ei([De.common,De.displacementmap,{referencePosition:{value:new X},nearDistance:{value:1},farDistance:{value:1e3}}]),vertexShader:ut.distance_vert,fragmentShader:ut.distance_frag},shadow:{uniforms:ei([De.lights,De.fog,{color:{value:new ht(0)},opacity:{value:1}}]),vertexShader:ut.shadow_vert,fragmentShader:ut.shadow_frag}};ai.physical={uniforms:ei([ai.standard.uniforms,{clearcoat:{value:0},clearcoatMap:{value:null},clearcoatMapTransform:{value:new at},clearcoatNormalMap:{value:null},clearcoatNormalMapTransform:{value:new at},clearcoatNormalScale:{value:new nt(1,1)},clearcoatRoughness:{value:0},clearcoatRoughnessMap:{value:null},clearcoatRoughnessMapTransform:{value:new at},diffuseRoughness:{value:0},diffuseRoughnessMap:{value:null},diffuseRoughnessMapTransform:{value:new at},dispersion:{value:0},retroreflectivity:{value:0},iridescence:{value:0},iridescenceMap:{value:null},iridescenceMapTransform:{value:new at},iridescenceIOR:{value:1.3},iridescenceThicknessMinimum:{value:100},iridescenceThicknessMaximum:{value:400},iridescenceThicknessMap:{value:null},iridescenceThicknessMapTransform:{value:new at},sheen:{value:0},sheenColor:{value:new ht(0)},sheenColorMap:{value:null},sheenColorMapTransform:{value:new at},sheenRoughness:{value:1},sheenRoughnessMap:{value:null},sheenRoughnessMapTransform:{value:new at},transmission:{value:0},transmissionMap:{value:null},transmissionMapTransform:{value:new at},transmissionSamplerSize:{value:new nt},transmissionSamplerMap:{value:null},thickness:{value:0},thicknessMap:{value:null},thicknessMapTransform:{value:new at},attenuationDistance:{value:0},attenuationColor:{value:new ht(0)},specularColor:{value:new ht(1,1,1)},specularColorMap:{value:null},specularColorMapTransform:{value:new at},specularIntensity:{value:1},specularIntensityMap:{value:null},specularIntensityMapTransform:{value:new at},anisotropyVector:{value:new nt},anisotropyMap:{value:null},anisotropyMapTransform:{value:new at}}]),vertexShader:ut.meshphysical_vert,fragmentShader:ut.meshphysical_frag};const dl={r:0,b:0,g:0},lw=new yt,E0=new at;E0.set(-1,0,0,0,1,0,0,0,1);function cw(i,e,t,n,r,s){const o=new ht(0);let a=r===!0?0:1,c,l,h=null,d=0,f=null;function p(S){let M=S.isScene===!0?S.background:null;if(M&&M.isTexture){const E=S.backgroundBlurriness>0;M=e.get(M,E)}return M}function _(S){let M=!1;const E=p(S);E===null?g(o,a):E&&E.isColor&&(g(E,1),M=!0);const C=i.xr.getEnvironmentBlendMode();C==="additive"?t.buffers.color.setClear(0,0,0,1,s):C==="alpha-blend"&&t.buffers.color.setClear(0,0,0,0,s),(i.autoClear||M)&&(t.buffers.depth.setTest(!0),t.buffers.depth.setMask(!0),t.buffers.color.setMask(!0),i.clear(i.autoClearColor,i.autoClearDepth,i.autoClearStencil))}function b(S,M){const E=p(M);E&&E.isCubeTexture?(l===void 0&&(l=new ze(new nn(1,1,1),new Qr({name:"BackgroundCubeMaterial",uniforms:So(ai.backgroundCube.uniforms),vertexShader:ai.backgroundCube.vertexShader,fragmentShader:ai.backgroundCube.fragmentShader,side:ci,depthTest:!1,depthWrite:!1,fog:!1,allowOverride:!1})),l.geometry.deleteAttribute("normal"),l.geometry.deleteAttribute("uv"),l.onBeforeRender=function(C,A,m){this.matrixWorld.copyPosition(m.matrixWorld)},Object.defineProperty(l.material,"envMap",{get:function(){return this.uniforms.envMap.value}}),n.update(l)),l.material.uniforms.envMap.value=E,l.material.uniforms.backgroundBlurriness.value=M.backgroundBlurriness,l.material.uniforms.backgroundIntensity.value=M.backgroundIntensity,l.material.uniforms.backgroundRotation.value.setFromMatrix4(lw.makeRotationFromEuler(M.backgroundRotation)).transpose(),E.isRenderTargetTexture===!1&&l.material.uniforms.backgroundRotation.value.premultiply(E0),l.material.toneMapped=xt.getTransfer(E.colorSpace)!==Ot,(h!==E||d!==E.version||f!==i.toneMapping)&&(l.material.needsUpdate=!0,h=E,d=E.version,f=i.toneMapping),l.layers.enableAll(),S.unshift(l,l.geometry,l.material,0,0,null)):E&&E.isTexture&&(c===void 0&&(c=new ze(new Ma(2,2),new Qr({name:"BackgroundMaterial",uniforms:So(ai.background.uniforms),vertexShader:ai.background.vertexShader,fragmentShader:ai.background.fragmentShader,side:Ss,depthTest:!1,depthWrite:!1,fog:!1,allowOverride:!1})),c.geometry.deleteAttribute("normal"),Object.defineProperty(c.material,"map",{get:function(){return this.uniforms.t2D.value}}),n.update(c)),c.material.uniforms.t2D.value=E,c.material.uniforms.backgroundIntensity.value=M.backgroundIntensity,c.material.toneMapped=xt.getTransfer(E.colorSpace)!==Ot,E.matrixAutoUpdate===!0&&E.updateMatrix(),c.material.uniforms.uvTransform.value.copy(E.matrix),(h!==E||d!==E.version||f!==i.toneMapping)&&(c.material.needsUpdate=!0,h=E,d=E.version,f=i.toneMapping),c.layers.enableAll(),S.unshift(c,c.geometry,c.material,0,0,null))}function g(S,M){S.getRGB(dl,v0(i)),t.buffers.color.setClear(dl.r,dl.g,dl.b,M,s)}function v(){l!==void 0&&(l.geometry.dispose(),l.material.dispose(),l=void 0),c!==void 0&&(c.geometry.dispose(),c.material.dispose(),c=void 0)}return{getClearColor:function(){return o},setClearColor:function(S,M=1){o.set(S),a=M,g(o,a)},getClearAlpha:function(){return a},setClearAlpha:function(S){a=S,g(o,a)},render:_,addToRenderList:b,dispose:v}}function uw(i,e){const t=i.getParameter(i.MAX_VERTEX_ATTRIBS),n={},r=f(null);let s=r,o=!1;function a(F,V,J,k,q){let re=!1;const $=d(F,k,J,V);s!==$&&(s=$,l(s.object)),re=p(F,k,J,q),re&&_(F,k,J,q),q!==null&&e.update(q,i.ELEMENT_ARRAY_BUFFER),(re||o)&&(o=!1,E(F,V,J,k),q!==null&&i.bindBuffer(i.ELEMENT_ARRAY_BUFFER,e.get(q).buffer))}function c(){return i.createVertexArray()}function l(F){return i.bindVertexArray(F)}function h(F){return i.deleteVertexArray(F)}function d(F,V,J,k){const q=k.wireframe===!0;let re=n[V.id];re===void 0&&(re={},n[V.id]=re);const $=F.isInstancedMesh===!0?F.id:0;let se=re[$];se===void 0&&(se={},re[$]=se);let ne=se[J.id];ne===void 0&&(ne={},se[J.id]=ne);let Z=ne[q];return Z===void 0&&(Z=f(c()),ne[q]=Z),Z}function f(F){const V=[],J=[],k=[];for(let q=0;q<t;q++)V[q]=0,J[q]=0,k[q]=0;return{geometry:null,program:null,wireframe:!1,newAttributes:V,enabledAttributes:J,attributeDivisors:k,object:F,attributes:{},index:null}}function p(F,V,J,k){const q=s.attributes,re=V.attributes;let $=0;const se=J.getAttributes();for(const ne in se)if(se[ne].location>=0){const ie=q[ne];let de=re[ne];if(de===void 0&&(ne==="instanceMatrix"&&F.instanceMatrix&&(de=F.instanceMatrix),ne==="instanceColor"&&F.instanceColor&&(de=F.instanceColor)),ie===void 0||ie.attribute!==de||de&&ie.data!==de.data)return!0;$++}return s.attributesNum!==$||s.index!==k}function _(F,V,J,k){const q={},re=V.attributes;let $=0;const se=J.getAttributes();for(const ne in se)if(se[ne].location>=0){let ie=re[ne];ie===void 0&&(ne==="instanceMatrix"&&F.instanceMatrix&&(ie=F.instanceMatrix),ne==="instanceColor"&&F.instanceColor&&(ie=F.instanceColor));const de={};de.attribute=ie,ie&&ie.data&&(de.data=ie.data),q[ne]=de,$++}s.attributes=q,s.attributesNum=$,s.index=k}function b(){const F=s.newAttributes;for(let V=0,J=F.length;V<J;V++)F[V]=0}function g(F){v(F,0)}function v(F,V){const J=s.newAttributes,k=s.enabledAttributes,q=s.attributeDivisors;J[F]=1,k[F]===0&&(i.enableVertexAttribArray(F),k[F]=1),q[F]!==V&&(i.vertexAttribDivisor(F,V),q[F]=V)}function S(){const F=s.newAttributes,V=s.enabledAttributes;for(let J=0,k=V.length;J<k;J++)V[J]!==F[J]&&(i.disableVertexAttribArray(J),V[J]=0)}function M(F,V,J,k,q,re,$){$===!0?i.vertexAttribIPointer(F,V,J,q,re):i.vertexAttribPointer(F,V,J,k,q,re)}function E(F,V,J,k){b();const q=k.attributes,re=J.getAttributes(),$=V.defaultAttributeValues;for(const se in re){const ne=re[se];if(ne.location>=0){let Z=q[se];if(Z===void 0&&(se==="instanceMatrix"&&F.instanceMatrix&&(Z=F.instanceMatrix),se==="instanceColor"&&F.instanceColor&&(Z=F.instanceColor)),Z!==void 0){const ie=Z.normalized,de=Z.itemSize,he=e.get(Z);if(he===void 0)continue;const ae=he.buffer,_e=he.type,xe=he.bytesPerElement,me=_e===i.INT||_e===i.UNSIGNED_INT||Z.gpuType===Nf;if(Z.isInterleavedBufferAttribute){const Me=Z.data,ke=Me.isInterleavedBuffer===!0?Me.stride:Me.itemSize,et=Z.offset;if(Me.isInstancedInterleavedBuffer||Me.isInstancedBufferAttribute){for(let Fe=0;Fe<ne.locationSize;Fe++)v(ne.location+Fe,Me.meshPerAttribute);F.isInstancedMesh!==!0&&k._maxInstanceCount===void 0&&(k._maxInstanceCount=Me.meshPerAttribute*Me.count)}else for(let Fe=0;Fe<ne.locationSize;Fe++)g(ne.location+Fe);i.bindBuffer(i.ARRAY_BUFFER,ae);for(let Fe=0;Fe<ne.locationSize;Fe++)M(ne.location+Fe,de/ne.locationSize,_e,ie,ke*xe,(et+de/ne.locationSize*Fe)*xe,me)}else{if(Z.isInstancedBufferAttribute){for(let Me=0;Me<ne.locationSize;Me++)v(ne.location+Me,Z.meshPerAttribute);F.isInstancedMesh!==!0&&k._maxInstanceCount===void 0&&(k._maxInstanceCount=Z.meshPerAttribute*Z.count)}else for(let Me=0;Me<ne.locationSize;Me++)g(ne.location+Me);i.bindBuffer(i.ARRAY_BUFFER,ae);for(let Me=0;Me<ne.locationSize;Me++)M(ne.location+Me,de/ne.locationSize,_e,ie,de*xe,de/ne.locationSize*Me*xe,me)}}else if($!==void 0){const ie=$[se];if(ie!==void 0)switch(ie.length){case 2:i.vertexAttrib2fv(ne.location,ie);break;case 3:i.vertexAttrib3fv(ne.location,ie);break;case 4:i.vertexAttrib4fv(ne.location,ie);break;default:i.vertexAttrib1fv(ne.location,ie)}}}}S()}function C(){O();for(const F in n){const V=n[F];for(const J in V){const k=V[J];for(const q in k){const re=k[q];for(const $ in re)h(re[$].object),delete re[$];delete k[q]}}delete n[F]}}function A(F){if(n[F.id]===void 0)return;const V=n[F.id];for(const J in V){const k=V[J];for(const q in k){const re=k[q];for(const $ in re)h(re[$].object),delete re[$];delete k[q]}}delete n[F.id]}function m(F){for(const V in n){const J=n[V];for(const k in J){const q=J[k];if(q[F.id]===void 0)continue;const re=q[F.id];for(const $ in re)h(re[$].object),delete re[$];delete q[F.id]}}}function T(F){for(const V in n){const J=n[V],k=F.isInstancedMesh===!0?F.id:0,q=J[k];if(q!==void 0){for(const re in q){const $=q[re];for(const se in $)h($[se].object),delete $[se];delete q[re]}delete J[k],Object.keys(J).length===0&&delete n[V]}}}function O(){D(),o=!0,s!==r&&(s=r,l(s.object))}function D(){r.geometry=null,r.program=null,r.wireframe=!1}return{setup:a,reset:O,resetDefaultState:D,dispose:C,releaseStatesOfGeometry:A,releaseStatesOfObject:T,releaseStatesOfProgram:m,initAttributes:b,enableAttribute:g,disableUnusedAttributes:S}}function hw(i,e,t){let n;function r(c){n=c}function s(c,l){i.drawArrays(n,c,l),t.update(l,n,1)}function o(c,l,h){h!==0&&(i.drawArraysInstanced(n,c,l,h),t.update(l,n,h))}function a(c,l,h){if(h===0)return;e.get("WEBGL_multi_draw").multiDrawArraysWEBGL(n,c,0,l,0,h);let f=0;for(let p=0;p<h;p++)f+=l[p];t.update(f,n,1)}this.setMode=r,this.render=s,this.renderInstances=o,this.renderMultiDraw=a}function fw(i,e,t,n){let r;function s(){if(r!==void 0)return r;if(e.has("EXT_texture_filter_anisotropic")===!0){const m=e.get("EXT_texture_filter_anisotropic");r=i.getParameter(m.MAX_TEXTURE_MAX_ANISOTROPY_EXT)}else r=0;return r}function o(m){return!(m!==rr&&n.convert(m)!==i.getParameter(i.IMPLEMENTATION_COLOR_READ_FORMAT))}function a(m){const T=m===lr&&(e.has("EXT_color_buffer_half_float")||e.has("EXT_color_buffer_float"));return!(m!==vi&&m!==zi&&!T&&n.convert(m)!==i.getParameter(i.IMPLEMENTATION_COLOR_READ_TYPE))}function c(m){if(m==="highp"){if(i.getShaderPrecisionFormat(i.VERTEX_SHADER,i.HIGH_FLOAT).precision>0&&i.getShaderPrecisionFormat(i.FRAGMENT_SHADER,i.HIGH_FLOAT).precision>0)return"highp";m="mediump"}return m==="mediump"&&i.getShaderPrecisionFormat(i.VERTEX_SHADER,i.MEDIUM_FLOAT).precision>0&&i.getShaderPrecisionFormat(i.FRAGMENT_SHADER,i.MEDIUM_FLOAT).precision>0?"mediump":"lowp"}let l=t.precision!==void 0?t.precision:"highp";const h=c(l);h!==l&&(Qe("WebGLRenderer:",l,"not supported, using",h,"instead."),l=h);const d=t.reversedDepthBuffer===!0&&e.has("EXT_clip_control"),f=t.logarithmicDepthBuffer===!0&&d===!1;t.reversedDepthBuffer===!0&&d===!1&&Qe("WebGLRenderer: Unable to use reversed depth buffer due to missing EXT_clip_control extension. Fallback to default depth buffer."),t.logarithmicDepthBuffer===!0&&d===!0&&Qe("WebGLRenderer: Logarithmic depth buffer is ignored when reversed depth buffer is enabled.");const p=i.getParameter(i.MAX_TEXTURE_IMAGE_UNITS),_=i.getParameter(i.MAX_VERTEX_TEXTURE_IMAGE_UNITS),b=i.getParameter(i.MAX_TEXTURE_SIZE),g=i.getParameter(i.MAX_CUBE_MAP_TEXTURE_SIZE),v=i.getParameter(i.MAX_VERTEX_ATTRIBS),S=i.getParameter(i.MAX_VERTEX_UNIFORM_VECTORS),M=i.getParameter(i.MAX_VARYING_VECTORS),E=i.getParameter(i.MAX_FRAGMENT_UNIFORM_VECTORS),C=i.getParameter(i.MAX_SAMPLES),A=i.getParameter(i.SAMPLES);return{isWebGL2:!0,getMaxAnisotropy:s,getMaxPrecision:c,textureFormatReadable:o,textureTypeReadable:a,precision:l,logarithmicDepthBuffer:f,reversedDepthBuffer:d,maxTextures:p,maxVertexTextures:_,maxTextureSize:b,maxCubemapSize:g,maxAttributes:v,maxVertexUniforms:S,maxVaryings:M,maxFragmentUniforms:E,maxSamples:C,samples:A}}function dw(i){const e=this;let t=null,n=0,r=!1,s=!1;const o=new yr,a=new at,c={value:null,needsUpdate:!1};this.uniform=c,this.numPlanes=0,this.numIntersection=0,this.init=function(d,f){const p=d.length!==0||f||n!==0||r;return r=f,n=d.length,p},this.beginShadows=function(){s=!0,h(null)},this.endShadows=function(){s=!1},this.setGlobalState=function(d,f){t=h(d,f,0)},this.setState=function(d,f,p){const _=d.clippingPlanes,b=d.clipIntersection,g=d.clipShadows,v=i.get(d);if(!r||_===null||_.length===0||s&&!g)s?h(null):l();else{const S=s?0:n,M=S*4;let E=v.clippingState||null;c.value=E,E=h(_,f,M,p);for(let C=0;C!==M;++C)E[C]=t[C];v.clippingState=E,this.numIntersection=b?this.numPlanes:0,this.numPlanes+=S}};function l(){c.value!==t&&(c.value=t,c.needsUpdate=n>0),e.numPlanes=n,e.numIntersection=0}function h(d,f,p,_){const b=d!==null?d.length:0;let g=null;if(b!==0){if(g=c.value,_!==!0||g===null){const v=p+b*4,S=f.matrixWorldInverse;a.getNormalMatrix(S),(g===null||g.length<v)&&(g=new Float32Array(v));for(let M=0,E=p;M!==b;++M,E+=4)o.copy(d[M]).applyMatrix4(S,a),o.normal.toArray(g,E),g[E+3]=o.constant}c.value=g,c.needsUpdate=!0}return e.numPlanes=b,e.numIntersection=0,g}}class Zf extends sr{constructor(e=1,t={}){super(e,e,t),this.isWebGLCubeRenderTarget=!0;const n={width:e,height:e,depth:1},r=[n,n,n,n,n,n];this.texture=new m0(r),this._setTextureOptions(t),this.texture.isRenderTargetTexture=!0}fromEquirectangularTexture(e,t){this.texture.type=t.type,this.texture.colorSpace=t.colorSpace,this.texture.generateMipmaps=t.generateMipmaps,this.texture.minFilter=t.minFilter,this.texture.magFilter=t.magFilter;const n={uniforms:{tEquirect:{value:null}},vertexShader:`

				varying vec3 vWorldDirection;

				vec3 transformDirection( in vec3 dir, in mat4 matrix ) {

					return normalize( ( matrix * vec4( dir, 0.0 ) ).xyz );

				}

				void main() {

					vWorldDirection = transformDirection( position, modelMatrix );

					#include <begin_vertex>
					#include <project_vertex>

				}
			`,fragmentShader:`

				uniform sampler2D tEquirect;

				varying vec3 vWorldDirection;

				#include <common>

				void main() {

					vec3 direction = normalize( vWorldDirection );

					vec2 sampleUV = equirectUv( direction );

					gl_FragColor = texture2D( tEquirect, sampleUV );

				}
			`},r=new nn(5,5,5),s=new Qr({name:"CubemapFromEquirect",uniforms:So(n.uniforms),vertexShader:n.vertexShader,fragmentShader:n.fragmentShader,side:ci,blending:uo});s.uniforms.tEquirect.value=t;const o=new ze(r,s),a=t.minFilter;return t.minFilter===Yr&&(t.minFilter=li),new lf(1,10,this).update(e,o),t.minFilter=a,o.geometry.dispose(),o.material.dispose(),this}clear(e,t=!0,n=!0,r=!0){const s=e.getRenderTarget();for(let o=0;o<6;o++)e.setRenderTarget(this,o),e.clear(t,n,r);e.setRenderTarget(s)}}const Um=256,pw=3,mw=20,w0=256,T0=16,gw=3,_w=new X,vw=new ht;class nc{constructor(e){this._renderer=e,this._cubeSize=0,this._sourceTarget=null,this._cubeCamera=new lf(1,10,null),this._boxMesh=new ze(new nn(5,5,5),null),this._cubemapMaterial=null,this._equirectMaterial=null,this._blurMaterial=null,this._ggxMaterial=null,this._integrationMaterial=null}fromScene(e,t=0,n=.1,r=100,s={}){const{size:o=256,position:a=_w}=s,c=this._renderer;this._setSize(o);const l=this._allocateTarget(),h=this._getSourceTarget(!0);t>0&&(h.texture.mipmapsAutoUpdate=!1);const d=c.autoClear,f=c.autoClearColor,p=c.autoClearDepth,_=c.autoClearStencil,b=e.background;c.autoClear=!0,c.autoClearColor=!0,c.autoClearDepth=!0,c.autoClearStencil=!0,b===null&&(e.background=c.getClearColor(vw));const g=new lf(n,r,h);return g.position.copy(a),g.update(c,e),c.autoClear=d,c.autoClearColor=f,c.autoClearDepth=p,c.autoClearStencil=_,e.background=b,t>0&&(h.texture.mipmapsAutoUpdate=!0,this._blur(l,t)),this._applyPMREM(l),l}fromEquirectangular(e,t=null){return this._fromTexture(e,t)}fromCubemap(e,t=null){return this._fromTexture(e,t)}compileCubemapShader(){this._cubemapMaterial===null&&(this._cubemapMaterial=km(),this._compileMaterial(this._cubemapMaterial))}compileEquirectangularShader(){this._equirectMaterial===null&&(this._equirectMaterial=Om(),this._compileMaterial(this._equirectMaterial))}dispose(){this._sourceTarget!==null&&this._sourceTarget.dispose(),this._cubemapMaterial!==null&&this._cubemapMaterial.dispose(),this._equirectMaterial!==null&&this._equirectMaterial.dispose(),this._blurMaterial!==null&&this._blurMaterial.dispose(),this._ggxMaterial!==null&&this._ggxMaterial.dispose(),this._integrationMaterial!==null&&this._integrationMaterial.dispose(),this._boxMesh.geometry.dispose()}static lodToRoughness(e,t){return t>0?1-Math.sqrt(1-e/t):0}_setSize(e){this._cubeSize=Math.max(Um,a0(e))}_fromTexture(e,t){e.mapping===vo||e.mapping===pa?this._setSize(e.image.length===0?Um:e.image[0].width||e.image[0].image.width):this._setSize(e.image.width/4);const n=t||this._allocateTarget();return this._textureToCubemap(e),this._applyPMREM(n),n}_allocateTarget(){const e=this._cubeSize,t=Fm(e,!1,!1),n=Math.log2(e)-pw;for(let r=0;r<=n;r++)t.texture.mipmaps.push({width:e>>r,height:e>>r});return t.texture.name="PMREM",t.texture.isPMREMTexture=!0,t}_getSourceTarget(e=!1){const t=this._cubeSize,n=this._sourceTarget;return(n===null||n.width!==t||e&&n.depthBuffer===!1)&&(n!==null&&n.dispose(),this._sourceTarget=Fm(t,!0,e)),this._sourceTarget}_compileMaterial(e){this._boxMesh.material=e,this._renderer.compile(this._boxMesh,this._cubeCamera.children[0])}_renderCube(e,t,n){const r=this._boxMesh,s=this._cubeCamera;r.material=n,s.renderTarget=e,s.activeMipmapLevel=t;const o=e.width>>t;e.viewport.set(0,0,o,o),s.update(this._renderer,r),e.viewport.set(0,0,e.width,e.height)}_textureToCubemap(e){let t;e.mapping===vo||e.mapping===pa?(this._cubemapMaterial===null&&(this._cubemapMaterial=km()),t=this._cubemapMaterial,t.uniforms.flipEnvMap.value=e.isRenderTargetTexture===!1?-1:1):(this._equirectMaterial===null&&(this._equirectMaterial=Om()),t=this._equirectMaterial),t.uniforms.envMap.value=e,this._renderCube(this._getSourceTarget(),0,t)}_applyPMREM(e){this._ggxMaterial===null&&(this._ggxMaterial=xw(),this._integrationMaterial=yw());const t=this._cubeSize,n=e.texture.mipmaps.length-1,r=this._ggxMaterial.uniforms;r.envMap.value=this._sourceTarget.texture;const s=this._integrationMaterial.uniforms;s.envMap.value=this._sourceTarget.texture,s.sourceLod.value=Math.log2(t/T0);for(let o=0;o<=n;o++){const a=nc.lodToRoughness(o,n);if(o>n-gw)s.roughness.value=a,this._renderCube(e,o,this._integrationMaterial);else{const c=a>0?Math.log2(t)+.5*Math.log2(6/(w0*Math.pow(a,4)))+.5:0;r.roughness.value=a,r.lodBias.value=c,this._renderCube(e,o,this._ggxMaterial)}}}_blur(e,t){this._blurMaterial===null&&(this._blurMaterial=Sw());const n=this._blurMaterial,r=n.uniforms,s=this._sourceTarget;r.sigma.value=Math.min(t,Math.PI)/Math.SQRT2,r.envMap.value=s.texture,this._renderCube(e,0,n),r.envMap.value=e.texture,this._renderCube(s,0,n)}}function Fm(i,e,t){return new Zf(i,{minFilter:Yr,generateMipmaps:e,type:lr,colorSpace:Zl,depthBuffer:t})}function ba(i,e,t){return new Qr({name:i,uniforms:e,vertexShader:ut.cube_vert,fragmentShader:t,side:ci,blending:uo,depthTest:!1,depthWrite:!1})}function xw(){return ba("PMREMGGXConvolution",{envMap:{value:null},roughness:{value:0},lodBias:{value:0}},`

		#define GGX_SAMPLES ${w0}u

		varying vec3 vWorldDirection;

		uniform samplerCube envMap;
		uniform float roughness;
		uniform float lodBias;

		#include <common>

		// Van der Corput radical inverse
		float radicalInverse_VdC( uint bits ) {

			bits = ( bits << 16u ) | ( bits >> 16u );
			bits = ( ( bits & 0x55555555u ) << 1u ) | ( ( bits & 0xAAAAAAAAu ) >> 1u );
			bits = ( ( bits & 0x33333333u ) << 2u ) | ( ( bits & 0xCCCCCCCCu ) >> 2u );
			bits = ( ( bits & 0x0F0F0F0Fu ) << 4u ) | ( ( bits & 0xF0F0F0F0u ) >> 4u );
			bits = ( ( bits & 0x00FF00FFu ) << 8u ) | ( ( bits & 0xFF00FF00u ) >> 8u );
			return float( bits ) * 2.3283064365386963e-10; // / 0x100000000

		}

		// Hammersley sequence
		vec2 hammersley( uint i, uint N ) {

			return vec2( float( i ) / float( N ), radicalInverse_VdC( i ) );

		}

		void main() {

			vec3 N = normalize( vWorldDirection );

			// For very low roughness, just sample the environment directly
			if ( roughness < 0.001 ) {

				gl_FragColor = vec4( textureLod( envMap, N, 0.0 ).rgb, 1.0 );
				return;

			}

			float alpha = roughness * roughness;
			float alpha2 = alpha * alpha;

			// Tangent space basis for VNDF sampling
			vec3 up = abs( N.z ) < 0.999 ? vec3( 0.0, 0.0, 1.0 ) : vec3( 1.0, 0.0, 0.0 );
			vec3 tangent = normalize( cross( up, N ) );
			vec3 bitangent = cross( N, tangent );

			vec3 prefilteredColor = vec3( 0.0 );
			float totalWeight = 0.0;

			for ( uint i = 0u; i < GGX_SAMPLES; i ++ ) {

				vec2 Xi = hammersley( i, GGX_SAMPLES );

				// With V = N, sample the reflected direction directly.
				float invQ = 1.0 / ( 1.0 - Xi.x + alpha2 * Xi.x );
				float NdotL = ( 1.0 - Xi.x - alpha2 * Xi.x ) * invQ;

				if ( NdotL > 0.0 ) {

					float phi = 2.0 * PI * Xi.y;
					float sinTheta = 2.0 * alpha * sqrt( Xi.x * ( 1.0 - Xi.x ) ) * invQ;
					vec3 L = N * NdotL + ( tangent * cos( phi ) + bitangent * sin( phi ) ) * sinTheta;

					// Match the source mip to the sample's solid angle. The terms
					// independent of the sample are precomputed in lodBias.
					float d = alpha2 * invQ;
					float lod = max( log2( d ) + lodBias, 0.0 );

					// Weight by NdotL for the split-sum approximation
					prefilteredColor += textureLod( envMap, L, lod ).rgb * NdotL;
					totalWeight += NdotL;

				}

			}

			gl_FragColor = vec4( prefilteredColor / totalWeight, 1.0 );

		}
	`)}function yw(){return ba("PMREMGGXIntegration",{envMap:{value:null},roughness:{value:0},sourceLod:{value:0},sourceSize:{value:T0}},`

		varying vec3 vWorldDirection;

		uniform samplerCube envMap;
		uniform float roughness;
		uniform float sourceLod;
		uniform int sourceSize;

		void main() {

			vec3 N = normalize( vWorldDirection );

			float alpha = roughness * roughness;
			float alpha2 = alpha * alpha;

			float texelSize = 2.0 / float( sourceSize );

			vec3 prefilteredColor = vec3( 0.0 );
			float totalWeight = 0.0;

			// Pair opposite texels: only the one in N's hemisphere contributes.
			for ( int face = 0; face < 3; face ++ ) {

				for ( int y = 0; y < sourceSize; y ++ ) {

					for ( int x = 0; x < sourceSize; x ++ ) {

						vec2 uv = ( vec2( x, y ) + 0.5 ) * texelSize - 1.0;
						vec3 texelDirection = face == 0 ? vec3( 1.0, uv ) : ( face == 1 ? vec3( uv.x, 1.0, uv.y ) : vec3( uv, 1.0 ) );

						float invDistance = inversesqrt( 1.0 + dot( uv, uv ) );
						float NdotL = dot( N, texelDirection );
						texelDirection *= NdotL < 0.0 ? - 1.0 : 1.0;
						NdotL = abs( NdotL ) * invDistance;

						// With V = N, NdotH squared is ( 1 + NdotL ) / 2. Common factors
						// in the GGX distribution and texel solid angle cancel when normalized.
						float d = 1.0 + alpha2 + ( alpha2 - 1.0 ) * NdotL;
						float weight = NdotL * invDistance * invDistance * invDistance / ( d * d );

						prefilteredColor += textureLod( envMap, texelDirection, sourceLod ).rgb * weight;
						totalWeight += weight;

					}

				}

			}

			gl_FragColor = vec4( prefilteredColor / totalWeight, 1.0 );

		}
	`)}function Sw(){return ba("PMREMSphericalGaussianBlur",{envMap:{value:null},sigma:{value:0}},`

		#define SAMPLES ${mw}
		#define GOLDEN_ANGLE 2.39996322973

		varying vec3 vWorldDirection;

		uniform samplerCube envMap;
		uniform float sigma;

		#include <common>

		void main() {

			vec3 outputDirection = normalize( vWorldDirection );

			vec3 up = abs( outputDirection.z ) < 0.999 ? vec3( 0.0, 0.0, 1.0 ) : vec3( 1.0, 0.0, 0.0 );
			vec3 tangent = normalize( cross( up, outputDirection ) );
			vec3 bitangent = cross( outputDirection, tangent );

			// Truncate the kernel at three standard deviations or at the antipode.
			float thetaMax = min( 3.0 * sigma, PI );
			float truncation = 1.0 - exp( - 0.5 * thetaMax * thetaMax / ( sigma * sigma ) );

			vec3 accumColor = vec3( 0.0 );
			float accumWeight = 0.0;

			for ( int i = 0; i < SAMPLES; i ++ ) {

				// Stratified inverse-CDF sampling of the Gaussian, placed on a golden-angle spiral.
				float stratum = ( float( i ) + 0.5 ) / float( SAMPLES );
				float theta = sigma * sqrt( - 2.0 * log( 1.0 - stratum * truncation ) );
				float phi = float( i ) * GOLDEN_ANGLE;

				vec3 offset = cos( phi ) * tangent + sin( phi ) * bitangent;
				vec3 sampleDirection = cos( theta ) * outputDirection + sin( theta ) * offset;

				// Correct the planar sample density to solid angle.
				float weight = sin( theta ) / theta;

				accumColor += weight * textureLod( envMap, sampleDirection, 0.0 ).rgb;
				accumWeight += weight;

			}

			gl_FragColor = vec4( accumColor / accumWeight, 1.0 );

		}
	`)}function Om(){return ba("PMREMEquirectangularToCubemap",{envMap:{value:null}},`

		varying vec3 vWorldDirection;

		uniform sampler2D envMap;

		#include <common>

		void main() {

			// Average four subpixel samples to preserve small, bright features.
			vec3 direction = normalize( vWorldDirection );
			vec3 dx = dFdx( direction ) * 0.25;
			vec3 dy = dFdy( direction ) * 0.25;

			vec3 color = textureLod( envMap, equirectUv( normalize( direction - dx - dy ) ), 0.0 ).rgb;
			color += textureLod( envMap, equirectUv( normalize( direction + dx - dy ) ), 0.0 ).rgb;
			color += textureLod( envMap, equirectUv( normalize( direction - dx + dy ) ), 0.0 ).rgb;
			color += textureLod( envMap, equirectUv( normalize( direction + dx + dy ) ), 0.0 ).rgb;
			gl_FragColor = vec4( color * 0.25, 1.0 );

		}
	`)}function km(){return ba("PMREMCubemapToCubemap",{envMap:{value:null},flipEnvMap:{value:-1}},`

		varying vec3 vWorldDirection;

		uniform samplerCube envMap;
		uniform float flipEnvMap;

		void main() {

			gl_FragColor = vec4( textureCube( envMap, vec3( flipEnvMap * vWorldDirection.x, vWorldDirection.yz ) ).rgb, 1.0 );

		}
	`)}function Mw(i){let e=new WeakMap,t=new WeakMap,n=null;function r(f,p=!1){return f==null?null:p?o(f):s(f)}function s(f){if(f&&f.isTexture){const p=f.mapping;if(p===pu||p===mu)if(e.has(f)){const _=e.get(f).texture;return a(_,f.mapping)}else{const _=f.image;if(_&&_.height>0){const b=new Zf(_.height);return b.fromEquirectangularTexture(i,f),e.set(f,b),f.addEventListener("dispose",l),a(b.texture,f.mapping)}else return null}}return f}function o(f){if(f&&f.isTexture&&f.isPMREMTexture!==!0){const p=f.mapping,_=p===pu||p===mu,b=p===vo||p===pa;if(_||b){let g=t.get(f);const v=g!==void 0?g.texture.pmremVersion:0;if(f.isRenderTargetTexture&&f.pmremVersion!==v)return n===null&&(n=new nc(i)),g=_?n.fromEquirectangular(f,g):n.fromCubemap(f,g),g.texture.pmremVersion=f.pmremVersion,t.set(f,g),g.texture;if(g!==void 0)return g.texture;{const S=f.image;return _&&S&&S.height>0||b&&S&&c(S)?(n===null&&(n=new nc(i)),g=_?n.fromEquirectangular(f):n.fromCubemap(f),g.texture.pmremVersion=f.pmremVersion,t.set(f,g),f.addEventListener("dispose",h),g.texture):null}}}return f}function a(f,p){return p===pu?f.mapping=vo:p===mu&&(f.mapping=pa),f}function c(f){let p=0;const _=6;for(let b=0;b<_;b++)f[b]!==void 0&&p++;return p===_}function l(f){const p=f.target;p.removeEventListener("dispose",l);const _=e.get(p);_!==void 0&&(e.delete(p),_.dispose())}function h(f){const p=f.target;p.removeEventListener("dispose",h);const _=t.get(p);_!==void 0&&(t.delete(p),_.dispose())}function d(){e=new WeakMap,t=new WeakMap,n!==null&&(n.dispose(),n=null)}return{get:r,dispose:d}}function bw(i){const e={};function t(n){if(e[n]!==void 0)return e[n];const r=i.getExtension(n);return e[n]=r,r}return{has:function(n){return t(n)!==null},init:function(){t("EXT_color_buffer_float"),t("WEBGL_clip_cull_distance"),t("OES_texture_float_linear"),t("EXT_color_buffer_half_float"),t("WEBGL_multisampled_render_to_texture"),t("WEBGL_render_shared_exponent")},get:function(n){const r=t(n);return r===null&&Il("WebGLRenderer: "+n+" extension not supported."),r}}}function Ew(i,e,t,n){const r={},s=new WeakMap,o=new FinalizationRegistry(_=>delete r[_]);function a(_){c(_.target)}function c(_){_.index!==null&&e.remove(_.index);for(const g in _.attributes)e.remove(_.attributes[g]);_.removeEventListener("dispose",a),delete r[_.id],o.unregister(_);const b=s.get(_);b&&(e.remove(b),s.delete(_)),n.releaseStatesOfGeometry(_),_.isInstancedBufferGeometry===!0&&delete _._maxInstanceCount,t.memory.geometries--}function l(_,b){return r[b.id]!==void 0||(b.addEventListener("dispose",a),r[b.id]=new WeakRef(b),o.register(b,b.id,b),t.memory.geometries++),b}function h(_){const b=_.attributes;for(const g in b)e.update(b[g],i.ARRAY_BUFFER)}function d(_){const b=_.index,g=_.attributes.position;let v=0;if(g===void 0)return;const S=b!==null?b.array.length:g.array.length/3-1,M=g.count>=65535?f0:h0,E=new M(Math.ceil(S/3)*6,1),C=E.array;if(b!==null){const m=b.array;v=b.version;for(let T=0,O=0;T<S;T+=3){const D=m[T+0],F=m[T+1],V=m[T+2];C[O++]=D,C[O++]=F,C[O++]=F,C[O++]=V,C[O++]=V,C[O++]=D}}else{v=g.version;for(let m=0,T=0;m<S;m+=3){const O=m+0,D=m+1,F=m+2;C[T++]=O,C[T++]=D,C[T++]=D,C[T++]=F,C[T++]=F,C[T++]=O}}E.version=v;const A=s.get(_);A&&e.remove(A),s.set(_,E)}function f(_){const b=s.get(_);if(b){const g=_.index;g!==null&&b.version<g.version&&d(_)}else d(_);return s.get(_)}function p(){for(const _ in r){const b=r[_].deref();b!==void 0&&c(b)}}return{get:l,update:h,getWireframeAttribute:f,dispose:p}}function ww(i,e,t){let n;function r(d){n=d}let s,o;function a(d){s=d.type,o=d.bytesPerElement}function c(d,f){i.drawElements(n,f,s,d*o),t.update(f,n,1)}function l(d,f,p){p!==0&&(i.drawElementsInstanced(n,f,s,d*o,p),t.update(f,n,p))}function h(d,f,p){if(p===0)return;e.get("WEBGL_multi_draw").multiDrawElementsWEBGL(n,f,0,s,d,0,p);let b=0;for(let g=0;g<p;g++)b+=f[g];t.update(b,n,1)}this.setMode=r,this.setIndex=a,this.render=c,this.renderInstances=l,this.renderMultiDraw=h}function Tw(i){const e={geometries:0,textures:0},t={frame:0,calls:0,triangles:0,points:0,lines:0};function n(s,o,a){switch(t.calls++,o){case i.TRIANGLES:t.triangles+=a*(s/3);break;case i.LINES:t.lines+=a*(s/2);break;case i.LINE_STRIP:t.lines+=a*(s-1);break;case i.LINE_LOOP:t.lines+=a*s;break;case i.POINTS:t.points+=a*s;break;default:wt("WebGLInfo: Unknown draw mode:",o);break}}function r(){t.calls=0,t.triangles=0,t.points=0,t.lines=0}return{memory:e,render:t,programs:null,autoReset:!0,reset:r,update:n}}function Aw(i,e,t){const n=new WeakMap,r=new Wt;function s(o,a,c){const l=o.morphTargetInfluences,h=a.morphAttributes.position||a.morphAttributes.normal||a.morphAttributes.color,d=h!==void 0?h.length:0;let f=n.get(a);if(f===void 0||f.count!==d){let O=function(){m.dispose(),n.delete(a),a.removeEventListener("dispose",O)};f!==void 0&&f.texture.dispose();const p=a.morphAttributes.position!==void 0,_=a.morphAttributes.normal!==void 0,b=a.morphAttributes.color!==void 0,g=a.morphAttributes.position||[],v=a.morphAttributes.normal||[],S=a.morphAttributes.color||[];let M=0;p===!0&&(M=1),_===!0&&(M=2),b===!0&&(M=3);let E=a.attributes.position.count*M,C=1;E>e.maxTextureSize&&(C=Math.ceil(E/e.maxTextureSize),E=e.maxTextureSize);const A=new Float32Array(E*C*4*d),m=new c0(A,E,C,d);m.type=zi,m.needsUpdate=!0;const T=M*4;for(let D=0;D<d;D++){const F=g[D],V=v[D],J=S[D],k=E*C*4*D;for(let q=0;q<F.count;q++){const re=q*T;p===!0&&(r.fromBufferAttribute(F,q),A[k+re+0]=r.x,A[k+re+1]=r.y,A[k+re+2]=r.z,A[k+re+3]=0),_===!0&&(r.fromBufferAttribute(V,q),A[k+re+4]=r.x,A[k+re+5]=r.y,A[k+re+6]=r.z,A[k+re+7]=0),b===!0&&(r.fromBufferAttribute(J,q),A[k+re+8]=r.x,A[k+re+9]=r.y,A[k+re+10]=r.z,A[k+re+11]=J.itemSize===4?r.w:1)}}f={count:d,texture:m,size:new nt(E,C)},n.set(a,f),a.addEventListener("dispose",O)}if(o.isInstancedMesh===!0&&o.morphTexture!==null)c.getUniforms().setValue(i,"morphTexture",o.morphTexture,t);else{let p=0;for(let b=0;b<l.length;b++)p+=l[b];const _=a.morphTargetsRelative?1:1-p;c.getUniforms().setValue(i,"morphTargetBaseInfluence",_),c.getUniforms().setValue(i,"morphTargetInfluences",l)}c.getUniforms().setValue(i,"morphTargetsTexture",f.texture,t),c.getUniforms().setValue(i,"morphTargetsTextureSize",f.size)}return{update:s}}function Rw(i,e,t,n,r){let s=new WeakMap;function o(l){const h=r.render.frame,d=l.geometry,f=e.get(l,d);if(s.get(f)!==h&&(e.update(f),s.set(f,h)),l.isInstancedMesh&&(l.hasEventListener("dispose",c)===!1&&l.addEventListener("dispose",c),s.get(l)!==h&&(t.update(l.instanceMatrix,i.ARRAY_BUFFER),l.instanceColor!==null&&t.update(l.instanceColor,i.ARRAY_BUFFER),s.set(l,h))),l.isSkinnedMesh){const p=l.skeleton;s.get(p)!==h&&(p.update(),s.set(p,h))}return f}function a(){s=new WeakMap}function c(l){const h=l.target;h.removeEventListener("dispose",c),n.releaseStatesOfObject(h),t.remove(h.instanceMatrix),h.instanceColor!==null&&t.remove(h.instanceColor)}return{update:o,dispose:a}}const Cw={[G_]:"LINEAR_TONE_MAPPING",[V_]:"REINHARD_TONE_MAPPING",[W_]:"CINEON_TONE_MAPPING",[X_]:"ACES_FILMIC_TONE_MAPPING",[Y_]:"AGX_TONE_MAPPING",[$_]:"NEUTRAL_TONE_MAPPING",[q_]:"CUSTOM_TONE_MAPPING"};function Pw(i,e,t,n,r,s){const o=new sr(e,t,{type:i,depthBuffer:r,stencilBuffer:s,samples:n?4:0,storeMultisampledDepthBuffer:!1,storeMultisampledStencilBuffer:!1,resolveDepthBuffer:!1,resolveStencilBuffer:!1});let a=null,c=null,l=null;const h=new hn;h.setAttribute("position",new Mt([-1,3,0,-1,-1,0,3,-1,0],3)),h.setAttribute("uv",new Mt([0,2,0,0,2,0],2));const d=new pM({uniforms:{tDiffuse:{value:null}},vertexShader:`
			precision highp float;

			uniform mat4 modelViewMatrix;
			uniform mat4 projectionMatrix;

			attribute vec3 position;
			attribute vec2 uv;

			varying vec2 vUv;

			void main() {
				vUv = uv;
				gl_Position = projectionMatrix * modelViewMatrix * vec4( position, 1.0 );
			}`,fragmentShader:`
			precision highp float;

			uniform sampler2D tDiffuse;

			varying vec2 vUv;

			#include <tonemapping_pars_fragment>
			#include <colorspace_pars_fragment>

			void main() {
				gl_FragColor = texture2D( tDiffuse, vUv );

				#ifdef LINEAR_TONE_MAPPING
					gl_FragColor.rgb = LinearToneMapping( gl_FragColor.rgb );
				#elif defined( REINHARD_TONE_MAPPING )
					gl_FragColor.rgb = ReinhardToneMapping( gl_FragColor.rgb );
				#elif defined( CINEON_TONE_MAPPING )
					gl_FragColor.rgb = CineonToneMapping( gl_FragColor.rgb );
				#elif defined( ACES_FILMIC_TONE_MAPPING )
					gl_FragColor.rgb = ACESFilmicToneMapping( gl_FragColor.rgb );
				#elif defined( AGX_TONE_MAPPING )
					gl_FragColor.rgb = AgXToneMapping( gl_FragColor.rgb );
				#elif defined( NEUTRAL_TONE_MAPPING )
					gl_FragColor.rgb = NeutralToneMapping( gl_FragColor.rgb );
				#elif defined( CUSTOM_TONE_MAPPING )
					gl_FragColor.rgb = CustomToneMapping( gl_FragColor.rgb );
				#endif

				#ifdef SRGB_TRANSFER
					gl_FragColor = sRGBTransferOETF( gl_FragColor );
				#endif
			}`,depthTest:!1,depthWrite:!1}),f=new ze(h,d),p=new S0(-1,1,1,-1,0,1);let _=null,b=null,g=!1,v,S=null,M=[],E=!1;this.setSize=function(C,A){o.setSize(C,A),a!==null&&a.setSize(C,A),c!==null&&c.setSize(C,A);for(let m=0;m<M.length;m++){const T=M[m];T.setSize&&T.setSize(C,A)}},this.setEffects=function(C){M=C,E=M.length>0&&M[0].isRenderPass===!0;const A=o.width,m=o.height;M.length>0&&a===null&&(a=new sr(A,m,{type:lr,depthBuffer:!1,stencilBuffer:!1}),c=new sr(A,m,{type:lr,depthBuffer:!1,stencilBuffer:!1}));const T=r===!0&&M.some(O=>O.needsDepthTexture===!0);T!==(o.depthTexture!==null)&&(T===!0&&l===null&&(l=new yo(A,m),s===!0&&(l.format=$r,l.type=xo)),o.dispose(),o.depthTexture=T?l:null,o.resolveDepthBuffer=T,o.storeMultisampledDepthBuffer=T);for(let O=0;O<M.length;O++){const D=M[O];D.setSize&&D.setSize(A,m),T&&D.needsDepthTexture===!0&&D.setDepthTexture&&D.setDepthTexture(l)}},this.begin=function(C,A){if(g||C.toneMapping===wr&&M.length===0)return!1;if(S=A,A!==null){const m=A.width,T=A.height;(o.width!==m||o.height!==T)&&this.setSize(m,T)}return E===!1&&C.setRenderTarget(o),v=C.toneMapping,C.toneMapping=wr,!0},this.hasRenderPass=function(){return E},this.end=function(C,A){C.toneMapping=v,g=!0;let m=o,T=a;for(let O=0;O<M.length;O++){const D=M[O];D.enabled!==!1&&(D.render(C,T,m,A),D.needsSwap!==!1&&(m=T,T=T===a?c:a))}if(_!==C.outputColorSpace||b!==C.toneMapping){_=C.outputColorSpace,b=C.toneMapping,d.defines={},xt.getTransfer(_)===Ot&&(d.defines.SRGB_TRANSFER="");const O=Cw[b];O&&(d.defines[O]=""),d.needsUpdate=!0}d.uniforms.tDiffuse.value=m.texture,C.setRenderTarget(S),C.render(f,p),S=null,g=!1},this.isCompositing=function(){return g},this.dispose=function(){o.dispose(),a!==null&&a.dispose(),c!==null&&c.dispose(),h.dispose(),d.dispose()}}const A0=new ni,R0=new yo(1,1),C0=new g0(1),P0=new c0,L0=new WS,D0=new m0,Bm=[],zm=[],Hm=new Float32Array(16),Gm=new Float32Array(9),Vm=new Float32Array(4);function wo(i,e,t){const n=i[0];if(n<=0||n>0)return i;const r=e*t;let s=Bm[r];if(s===void 0&&(s=new Float32Array(r),Bm[r]=s),e!==0){n.toArray(s,0);for(let o=1,a=0;o!==e;++o)a+=t,i[o].toArray(s,a)}return s}function An(i,e){if(i.length!==e.length)return!1;for(let t=0,n=i.length;t<n;t++)if(i[t]!==e[t])return!1;return!0}function Rn(i,e){for(let t=0,n=e.length;t<n;t++)i[t]=e[t]}function vc(i,e){let t=zm[e];t===void 0&&(t=new Int32Array(e),zm[e]=t);for(let n=0;n!==e;++n)t[n]=i.allocateTextureUnit();return t}function Lw(i,e){const t=this.cache;t[0]!==e&&(i.uniform1f(this.addr,e),t[0]=e)}function Dw(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y)&&(i.uniform2f(this.addr,e.x,e.y),t[0]=e.x,t[1]=e.y);else{if(An(t,e))return;i.uniform2fv(this.addr,e),Rn(t,e)}}function Iw(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y||t[2]!==e.z)&&(i.uniform3f(this.addr,e.x,e.y,e.z),t[0]=e.x,t[1]=e.y,t[2]=e.z);else if(e.r!==void 0)(t[0]!==e.r||t[1]!==e.g||t[2]!==e.b)&&(i.uniform3f(this.addr,e.r,e.g,e.b),t[0]=e.r,t[1]=e.g,t[2]=e.b);else{if(An(t,e))return;i.uniform3fv(this.addr,e),Rn(t,e)}}function Nw(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y||t[2]!==e.z||t[3]!==e.w)&&(i.uniform4f(this.addr,e.x,e.y,e.z,e.w),t[0]=e.x,t[1]=e.y,t[2]=e.z,t[3]=e.w);else{if(An(t,e))return;i.uniform4fv(this.addr,e),Rn(t,e)}}function Uw(i,e){const t=this.cache,n=e.elements;if(n===void 0){if(An(t,e))return;i.uniformMatrix2fv(this.addr,!1,e),Rn(t,e)}else{if(An(t,n))return;Vm.set(n),i.uniformMatrix2fv(this.addr,!1,Vm),Rn(t,n)}}function Fw(i,e){const t=this.cache,n=e.elements;if(n===void 0){if(An(t,e))return;i.uniformMatrix3fv(this.addr,!1,e),Rn(t,e)}else{if(An(t,n))return;Gm.set(n),i.uniformMatrix3fv(this.addr,!1,Gm),Rn(t,n)}}function Ow(i,e){const t=this.cache,n=e.elements;if(n===void 0){if(An(t,e))return;i.uniformMatrix4fv(this.addr,!1,e),Rn(t,e)}else{if(An(t,n))return;Hm.set(n),i.uniformMatrix4fv(this.addr,!1,Hm),Rn(t,n)}}function kw(i,e){const t=this.cache;t[0]!==e&&(i.uniform1i(this.addr,e),t[0]=e)}function Bw(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y)&&(i.uniform2i(this.addr,e.x,e.y),t[0]=e.x,t[1]=e.y);else{if(An(t,e))return;i.uniform2iv(this.addr,e),Rn(t,e)}}function zw(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y||t[2]!==e.z)&&(i.uniform3i(this.addr,e.x,e.y,e.z),t[0]=e.x,t[1]=e.y,t[2]=e.z);else{if(An(t,e))return;i.uniform3iv(this.addr,e),Rn(t,e)}}function Hw(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y||t[2]!==e.z||t[3]!==e.w)&&(i.uniform4i(this.addr,e.x,e.y,e.z,e.w),t[0]=e.x,t[1]=e.y,t[2]=e.z,t[3]=e.w);else{if(An(t,e))return;i.uniform4iv(this.addr,e),Rn(t,e)}}function Gw(i,e){const t=this.cache;t[0]!==e&&(i.uniform1ui(this.addr,e),t[0]=e)}function Vw(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y)&&(i.uniform2ui(this.addr,e.x,e.y),t[0]=e.x,t[1]=e.y);else{if(An(t,e))return;i.uniform2uiv(this.addr,e),Rn(t,e)}}function Ww(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y||t[2]!==e.z)&&(i.uniform3ui(this.addr,e.x,e.y,e.z),t[0]=e.x,t[1]=e.y,t[2]=e.z);else{if(An(t,e))return;i.uniform3uiv(this.addr,e),Rn(t,e)}}function Xw(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y||t[2]!==e.z||t[3]!==e.w)&&(i.uniform4ui(this.addr,e.x,e.y,e.z,e.w),t[0]=e.x,t[1]=e.y,t[2]=e.z,t[3]=e.w);else{if(An(t,e))return;i.uniform4uiv(this.addr,e),Rn(t,e)}}function xc(i){return i.version===0&&(i.compareFunction=r0,i.needsUpdate=!0),i}function qw(i,e,t){const n=this.cache,r=t.allocateTextureUnit();n[0]!==r&&(i.uniform1i(this.addr,r),n[0]=r);let s;this.type===i.SAMPLER_2D_SHADOW?s=xc(R0):s=A0,t.setTexture2D(e||s,r)}function Yw(i,e,t){const n=this.cache,r=t.allocateTextureUnit();n[0]!==r&&(i.uniform1i(this.addr,r),n[0]=r),t.setTexture3D(e||L0,r)}function $w(i,e,t){const n=this.cache,r=t.allocateTextureUnit();n[0]!==r&&(i.uniform1i(this.addr,r),n[0]=r);let s;this.type===i.SAMPLER_CUBE_SHADOW?s=xc(C0):s=D0,t.setTextureCube(e||s,r)}function Kw(i,e,t){const n=this.cache,r=t.allocateTextureUnit();n[0]!==r&&(i.uniform1i(this.addr,r),n[0]=r),t.setTexture2DArray(e||P0,r)}function Zw(i){switch(i){case 5126:return Lw;case 35664:return Dw;case 35665:return Iw;case 35666:return Nw;case 35674:return Uw;case 35675:return Fw;case 35676:return Ow;case 5124:case 35670:return kw;case 35667:case 35671:return Bw;case 35668:case 35672:return zw;case 35669:case 35673:return Hw;case 5125:return Gw;case 36294:return Vw;case 36295:return Ww;case 36296:return Xw;case 35678:case 36198:case 36298:case 36306:case 35682:return qw;case 35679:case 36299:case 36307:return Yw;case 35680:case 36300:case 36308:case 36293:return $w;case 36289:case 36303:case 36311:case 36292:return Kw}}function jw(i,e){i.uniform1fv(this.addr,e)}function Jw(i,e){const t=wo(e,this.size,2);i.uniform2fv(this.addr,t)}function Qw(i,e){const t=wo(e,this.size,3);i.uniform3fv(this.addr,t)}function e1(i,e){const t=wo(e,this.size,4);i.uniform4fv(this.addr,t)}function t1(i,e){const t=wo(e,this.size,4);i.uniformMatrix2fv(this.addr,!1,t)}function n1(i,e){const t=wo(e,this.size,9);i.uniformMatrix3fv(this.addr,!1,t)}function i1(i,e){const t=wo(e,this.size,16);i.uniformMatrix4fv(this.addr,!1,t)}function r1(i,e){i.uniform1iv(this.addr,e)}function s1(i,e){i.uniform2iv(this.addr,e)}function o1(i,e){i.uniform3iv(this.addr,e)}function a1(i,e){i.uniform4iv(this.addr,e)}function l1(i,e){i.uniform1uiv(this.addr,e)}function c1(i,e){i.uniform2uiv(this.addr,e)}function u1(i,e){i.uniform3uiv(this.addr,e)}function h1(i,e){i.uniform4uiv(this.addr,e)}function f1(i,e,t){const n=this.cache,r=e.length,s=vc(t,r);An(n,s)||(i.uniform1iv(this.addr,s),Rn(n,s));let o;this.type===i.SAMPLER_2D_SHADOW?o=xc(R0):o=A0;for(let a=0;a!==r;++a)t.setTexture2D(e[a]||o,s[a])}function d1(i,e,t){const n=this.cache,r=e.length,s=vc(t,r);An(n,s)||(i.uniform1iv(this.addr,s),Rn(n,s));for(let o=0;o!==r;++o)t.setTexture3D(e[o]||L0,s[o])}function p1(i,e,t){const n=this.cache,r=e.length,s=vc(t,r);An(n,s)||(i.uniform1iv(this.addr,s),Rn(n,s));let o;this.type===i.SAMPLER_CUBE_SHADOW?o=xc(C0):o=D0;for(let a=0;a!==r;++a)t.setTextureCube(e[a]||o,s[a])}function m1(i,e,t){const n=this.cache,r=e.length,s=vc(t,r);An(n,s)||(i.uniform1iv(this.addr,s),Rn(n,s));for(let o=0;o!==r;++o)t.setTexture2DArray(e[o]||P0,s[o])}function g1(i){switch(i){case 5126:return jw;case 35664:return Jw;case 35665:return Qw;case 35666:return e1;case 35674:return t1;case 35675:return n1;case 35676:return i1;case 5124:case 35670:return r1;case 35667:case 35671:return s1;case 35668:case 35672:return o1;case 35669:case 35673:return a1;case 5125:return l1;case 36294:return c1;case 36295:return u1;case 36296:return h1;case 35678:case 36198:case 36298:case 36306:case 35682:return f1;case 35679:case 36299:case 36307:return d1;case 35680:case 36300:case 36308:case 36293:return p1;case 36289:case 36303:case 36311:case 36292:return m1}}class _1{constructor(e,t,n){this.id=e,this.addr=n,this.cache=[],this.type=t.type,this.setValue=Zw(t.type)}}class v1{constructor(e,t,n){this.id=e,this.addr=n,this.cache=[],this.type=t.type,this.size=t.size,this.setValue=g1(t.type)}}class x1{constructor(e){this.id=e,this.seq=[],this.map={}}setValue(e,t,n){const r=this.seq;for(let s=0,o=r.length;s!==o;++s){const a=r[s];a.setValue(e,t[a.id],n)}}}const Xu=/(\w+)(\])?(\[|\.)?/g;function Wm(i,e){i.seq.push(e),i.map[e.id]=e}function y1(i,e,t){const n=i.name,r=n.length;for(Xu.lastIndex=0;;){const s=Xu.exec(n),o=Xu.lastIndex;let a=s[1];const c=s[2]==="]",l=s[3];if(c&&(a=a|0),l===void 0||l==="["&&o+2===r){Wm(t,l===void 0?new _1(a,i,e):new v1(a,i,e));break}else{let d=t.map[a];d===void 0&&(d=new x1(a),Wm(t,d)),t=d}}}class Nl{constructor(e,t){this.seq=[],this.map={};const n=e.getProgramParameter(t,e.ACTIVE_UNIFORMS);for(let o=0;o<n;++o){const a=e.getActiveUniform(t,o),c=e.getUniformLocation(t,a.name);y1(a,c,this)}const r=[],s=[];for(const o of this.seq)o.type===e.SAMPLER_2D_SHADOW||o.type===e.SAMPLER_CUBE_SHADOW||o.type===e.SAMPLER_2D_ARRAY_SHADOW?r.push(o):s.push(o);r.length>0&&(this.seq=r.concat(s))}setValue(e,t,n,r){const s=this.map[t];s!==void 0&&s.setValue(e,n,r)}setOptional(e,t,n){const r=t[n];r!==void 0&&this.setValue(e,n,r)}static upload(e,t,n,r){for(let s=0,o=t.length;s!==o;++s){const a=t[s],c=n[a.id];c.needsUpdate!==!1&&a.setValue(e,c.value,r)}}static seqWithValue(e,t){const n=[];for(let r=0,s=e.length;r!==s;++r){const o=e[r];o.id in t&&n.push(o)}return n}}function Xm(i,e,t){const n=i.createShader(e);return i.shaderSource(n,t),i.compileShader(n),n}const S1=37297;let M1=0;function b1(i,e){const t=i.split(`
`),n=[],r=Math.max(e-6,0),s=Math.min(e+6,t.length);for(let o=r;o<s;o++){const a=o+1;n.push(`${a===e?">":" "} ${a}: ${t[o]}`)}return n.join(`
`)}const qm=new at;function E1(i){xt._getMatrix(qm,xt.workingColorSpace,i);const e=`mat3( ${qm.elements.map(t=>t.toFixed(4))} )`;switch(xt.getTransfer(i)){case jl:return[e,"LinearTransferOETF"];case Ot:return[e,"sRGBTransferOETF"];default:return Qe("WebGLProgram: Unsupported color space: ",i),[e,"LinearTransferOETF"]}}function Ym(i,e,t){const n=i.getShaderParameter(e,i.COMPILE_STATUS),s=(i.getShaderInfoLog(e)||"").trim();if(n&&s==="")return"";const o=/ERROR: 0:(\d+)/.exec(s);if(o){const a=parseInt(o[1]);return t.toUpperCase()+`

`+s+`

`+b1(i.getShaderSource(e),a)}else return s}function w1(i,e){const t=E1(e);return[`vec4 ${i}( vec4 value ) {`,`	return ${t[1]}( vec4( ${t[0]} * value.rgb, value.a ) );`,"}"].join(`
`)}const T1={[G_]:"Linear",[V_]:"Reinhard",[W_]:"Cineon",[X_]:"ACESFilmic",[Y_]:"AgX",[$_]:"Neutral",[q_]:"Custom"};function A1(i,e){const t=T1[e];return t===void 0?(Qe("WebGLProgram: Unsupported toneMapping:",e),"vec3 "+i+"( vec3 color ) { return LinearToneMapping( color ); }"):"vec3 "+i+"( vec3 color ) { return "+t+"ToneMapping( color ); }"}const pl=new X;function R1(){xt.getLuminanceCoefficients(pl);const i=pl.x.toFixed(4),e=pl.y.toFixed(4),t=pl.z.toFixed(4);return["float luminance( const in vec3 rgb ) {",`	const vec3 weights = vec3( ${i}, ${e}, ${t} );`,"	return dot( weights, rgb );","}"].join(`
`)}function C1(i){return[i.extensionClipCullDistance?"#extension GL_ANGLE_clip_cull_distance : require":"",i.extensionMultiDraw?"#extension GL_ANGLE_multi_draw : require":""].filter(ta).join(`
`)}function P1(i){const e=[];for(const t in i){const n=i[t];n!==!1&&e.push("#define "+t+" "+n)}return e.join(`
`)}function L1(i,e){const t={},n=i.getProgramParameter(e,i.ACTIVE_ATTRIBUTES);for(let r=0;r<n;r++){const s=i.getActiveAttrib(e,r),o=s.name;let a=1;s.type===i.FLOAT_MAT2&&(a=2),s.type===i.FLOAT_MAT3&&(a=3),s.type===i.FLOAT_MAT4&&(a=4),t[o]={type:s.type,location:i.getAttribLocation(e,o),locationSize:a}}return t}function ta(i){return i!==""}function $m(i,e){const t=e.numSpotLightShadows+e.numSpotLightMaps-e.numSpotLightShadowsWithMaps;return i.replace(/NUM_SUN_LIGHTS/g,e.numSunLights).replace(/NUM_DIR_LIGHTS/g,e.numDirLights).replace(/NUM_SPOT_LIGHTS/g,e.numSpotLights).replace(/NUM_SPOT_LIGHT_MAPS/g,e.numSpotLightMaps).replace(/NUM_SPOT_LIGHT_COORDS/g,t).replace(/NUM_RECT_AREA_LIGHTS/g,e.numRectAreaLights).replace(/NUM_POINT_LIGHTS/g,e.numPointLights).replace(/NUM_HEMI_LIGHTS/g,e.numHemiLights).replace(/NUM_SUN_LIGHT_SHADOWS/g,e.numSunLightShadows).replace(/NUM_DIR_LIGHT_SHADOWS/g,e.numDirLightShadows).replace(/NUM_SPOT_LIGHT_SHADOWS_WITH_MAPS/g,e.numSpotLightShadowsWithMaps).replace(/NUM_SPOT_LIGHT_SHADOWS/g,e.numSpotLightShadows).replace(/NUM_POINT_LIGHT_SHADOWS/g,e.numPointLightShadows).replace(/NUM_LIGHT_PROBE_GRIDS/g,e.numLightProbeGrids)}function Km(i,e){return i.replace(/NUM_CLIPPING_PLANES/g,e.numClippingPlanes).replace(/UNION_CLIPPING_PLANES/g,e.numClippingPlanes-e.numClipIntersection)}const D1=/^[ \t]*#include +<([\w\d./]+)>/gm;function hf(i){return i.replace(D1,I1)}function I1(i,e){const t=ut[e];if(t===void 0)throw new Error("THREE.WebGLProgram: Can not resolve #include <"+e+">");return hf(t)}const N1=/#pragma unroll_loop_start\s+for\s*\(\s*int\s+i\s*=\s*(\d+)\s*;\s*i\s*<\s*(\d+)\s*;\s*i\s*\+\+\s*\)\s*{([\s\S]+?)}\s+#pragma unroll_loop_end/g;function Zm(i){return i.replace(N1,U1)}function U1(i,e,t,n){let r="";for(let s=parseInt(e);s<parseInt(t);s++)r+=n.replace(/\[\s*i\s*\]/g,"[ "+s+" ]").replace(/UNROLLED_LOOP_INDEX/g,s);return r}function jm(i){let e=`precision ${i.precision} float;
	precision ${i.precision} int;
	precision ${i.precision} sampler2D;
	precision ${i.precision} samplerCube;
	precision ${i.precision} sampler3D;
	precision ${i.precision} sampler2DArray;
	precision ${i.precision} sampler2DShadow;
	precision ${i.precision} samplerCubeShadow;
	precision ${i.precision} sampler2DArrayShadow;
	precision ${i.precision} isampler2D;
	precision ${i.precision} isampler3D;
	precision ${i.precision} isamplerCube;
	precision ${i.precision} isampler2DArray;
	precision ${i.precision} usampler2D;
	precision ${i.precision} usampler3D;
	precision ${i.precision} usamplerCube;
	precision ${i.precision} usampler2DArray;
	`;return i.precision==="highp"?e+=`
#define HIGH_PRECISION`:i.precision==="mediump"?e+=`
#define MEDIUM_PRECISION`:i.precision==="lowp"&&(e+=`
#define LOW_PRECISION`),e}const F1={[Rl]:"SHADOWMAP_TYPE_PCF",[ea]:"SHADOWMAP_TYPE_VSM"};function O1(i){return F1[i.shadowMapType]||"SHADOWMAP_TYPE_BASIC"}const k1={[pa]:"ENVMAP_MODE_REFRACTION"};function B1(i){return i.envMap===!1?"ENVMAP_MODE_REFLECTION":k1[i.envMapMode]||"ENVMAP_MODE_REFLECTION"}const z1={[If]:"ENVMAP_BLENDING_MULTIPLY",[cS]:"ENVMAP_BLENDING_MIX",[uS]:"ENVMAP_BLENDING_ADD"};function H1(i){return i.envMap===!1?"ENVMAP_BLENDING_NONE":z1[i.combine]||"ENVMAP_BLENDING_NONE"}function G1(i,e,t,n){const r=i.getContext(),s=t.defines;let o=t.vertexShader,a=t.fragmentShader;const c=O1(t),l=t.envMapPMREM===!0?"ENVMAP_TYPE_PMREM":"ENVMAP_TYPE_CUBE",h=B1(t),d=H1(t),f=C1(t),p=P1(s),_=r.createProgram();let b,g,v=t.glslVersion?"#version "+t.glslVersion+`
`:"";t.isRawShaderMaterial?(b=["#define SHADER_TYPE "+t.shaderType,"#define SHADER_NAME "+t.shaderName,p].filter(ta).join(`
`),b.length>0&&(b+=`
`),g=["#define SHADER_TYPE "+t.shaderType,"#define SHADER_NAME "+t.shaderName,p].filter(ta).join(`
`),g.length>0&&(g+=`
`)):(b=[jm(t),"#define SHADER_TYPE "+t.shaderType,"#define SHADER_NAME "+t.shaderName,p,t.extensionClipCullDistance?"#define USE_CLIP_DISTANCE":"",t.batching?"#define USE_BATCHING":"",t.batchingColor?"#define USE_BATCHING_COLOR":"",t.instancing?"#define USE_INSTANCING":"",t.instancingColor?"#define USE_INSTANCING_COLOR":"",t.instancingMorph?"#define USE_INSTANCING_MORPH":"",t.useFog&&t.fog?"#define USE_FOG":"",t.useFog&&t.fogExp2?"#define FOG_EXP2":"",t.map?"#define USE_MAP":"",t.envMap?"#define USE_ENVMAP":"",t.envMap?"#define "+h:"",t.lightMap?"#define USE_LIGHTMAP":"",t.aoMap?"#define USE_AOMAP":"",t.bumpMap?"#define USE_BUMPMAP":"",t.normalMap?"#define USE_NORMALMAP":"",t.normalMapObjectSpace?"#define USE_NORMALMAP_OBJECTSPACE":"",t.normalMapTangentSpace?"#define USE_NORMALMAP_TANGENTSPACE":"",t.displacementMap?"#define USE_DISPLACEMENTMAP":"",t.emissiveMap?"#define USE_EMISSIVEMAP":"",t.anisotropy?"#define USE_ANISOTROPY":"",t.anisotropyMap?"#define USE_ANISOTROPYMAP":"",t.clearcoatMap?"#define USE_CLEARCOATMAP":"",t.clearcoatRoughnessMap?"#define USE_CLEARCOAT_ROUGHNESSMAP":"",t.clearcoatNormalMap?"#define USE_CLEARCOAT_NORMALMAP":"",t.diffuseRoughnessMap?"#define USE_DIFFUSE_ROUGHNESSMAP":"",t.iridescenceMap?"#define USE_IRIDESCENCEMAP":"",t.iridescenceThicknessMap?"#define USE_IRIDESCENCE_THICKNESSMAP":"",t.specularMap?"#define USE_SPECULARMAP":"",t.specularColorMap?"#define USE_SPECULAR_COLORMAP":"",t.specularIntensityMap?"#define USE_SPECULAR_INTENSITYMAP":"",t.roughnessMap?"#define USE_ROUGHNESSMAP":"",t.metalnessMap?"#define USE_METALNESSMAP":"",t.alphaMap?"#define USE_ALPHAMAP":"",t.alphaHash?"#define USE_ALPHAHASH":"",t.transmission?"#define USE_TRANSMISSION":"",t.transmissionMap?"#define USE_TRANSMISSIONMAP":"",t.thicknessMap?"#define USE_THICKNESSMAP":"",t.sheenColorMap?"#define USE_SHEEN_COLORMAP":"",t.sheenRoughnessMap?"#define USE_SHEEN_ROUGHNESSMAP":"",t.mapUv?"#define MAP_UV "+t.mapUv:"",t.alphaMapUv?"#define ALPHAMAP_UV "+t.alphaMapUv:"",t.lightMapUv?"#define LIGHTMAP_UV "+t.lightMapUv:"",t.aoMapUv?"#define AOMAP_UV "+t.aoMapUv:"",t.emissiveMapUv?"#define EMISSIVEMAP_UV "+t.emissiveMapUv:"",t.bumpMapUv?"#define BUMPMAP_UV "+t.bumpMapUv:"",t.normalMapUv?"#define NORMALMAP_UV "+t.normalMapUv:"",t.displacementMapUv?"#define DISPLACEMENTMAP_UV "+t.displacementMapUv:"",t.metalnessMapUv?"#define METALNESSMAP_UV "+t.metalnessMapUv:"",t.roughnessMapUv?"#define ROUGHNESSMAP_UV "+t.roughnessMapUv:"",t.anisotropyMapUv?"#define ANISOTROPYMAP_UV "+t.anisotropyMapUv:"",t.clearcoatMapUv?"#define CLEARCOATMAP_UV "+t.clearcoatMapUv:"",t.clearcoatNormalMapUv?"#define CLEARCOAT_NORMALMAP_UV "+t.clearcoatNormalMapUv:"",t.clearcoatRoughnessMapUv?"#define CLEARCOAT_ROUGHNESSMAP_UV "+t.clearcoatRoughnessMapUv:"",t.diffuseRoughnessMapUv?"#define DIFFUSE_ROUGHNESSMAP_UV "+t.diffuseRoughnessMapUv:"",t.iridescenceMapUv?"#define IRIDESCENCEMAP_UV "+t.iridescenceMapUv:"",t.iridescenceThicknessMapUv?"#define IRIDESCENCE_THICKNESSMAP_UV "+t.iridescenceThicknessMapUv:"",t.sheenColorMapUv?"#define SHEEN_COLORMAP_UV "+t.sheenColorMapUv:"",t.sheenRoughnessMapUv?"#define SHEEN_ROUGHNESSMAP_UV "+t.sheenRoughnessMapUv:"",t.specularMapUv?"#define SPECULARMAP_UV "+t.specularMapUv:"",t.specularColorMapUv?"#define SPECULAR_COLORMAP_UV "+t.specularColorMapUv:"",t.specularIntensityMapUv?"#define SPECULAR_INTENSITYMAP_UV "+t.specularIntensityMapUv:"",t.transmissionMapUv?"#define TRANSMISSIONMAP_UV "+t.transmissionMapUv:"",t.thicknessMapUv?"#define THICKNESSMAP_UV "+t.thicknessMapUv:"",t.vertexTangents&&t.flatShading===!1?"#define USE_TANGENT":"",t.vertexNormals?"#define HAS_NORMAL":"",t.vertexColors?"#define USE_COLOR":"",t.vertexAlphas?"#define USE_COLOR_ALPHA":"",t.vertexUv1s?"#define USE_UV1":"",t.vertexUv2s?"#define USE_UV2":"",t.vertexUv3s?"#define USE_UV3":"",t.pointsUvs?"#define USE_POINTS_UV":"",t.flatShading?"#define FLAT_SHADED":"",t.skinning?"#define USE_SKINNING":"",t.morphTargets?"#define USE_MORPHTARGETS":"",t.morphNormals&&t.flatShading===!1?"#define USE_MORPHNORMALS":"",t.morphColors?"#define USE_MORPHCOLORS":"",t.morphTargetsCount>0?"#define MORPHTARGETS_TEXTURE_STRIDE "+t.morphTextureStride:"",t.morphTargetsCount>0?"#define MORPHTARGETS_COUNT "+t.morphTargetsCount:"",t.doubleSided?"#define DOUBLE_SIDED":"",t.flipSided?"#define FLIP_SIDED":"",t.shadowMapEnabled?"#define USE_SHADOWMAP":"",t.shadowMapEnabled?"#define "+c:"",t.sizeAttenuation?"#define USE_SIZEATTENUATION":"",t.numLightProbes>0?"#define USE_LIGHT_PROBES":"",t.logarithmicDepthBuffer?"#define USE_LOGARITHMIC_DEPTH_BUFFER":"",t.reversedDepthBuffer?"#define USE_REVERSED_DEPTH_BUFFER":"","uniform mat4 modelMatrix;","uniform mat4 modelViewMatrix;","uniform mat4 projectionMatrix;","uniform mat4 viewMatrix;","uniform mat3 normalMatrix;","uniform vec3 cameraPosition;","uniform bool isOrthographic;","#ifdef USE_INSTANCING","	attribute mat4 instanceMatrix;","#endif","#ifdef USE_INSTANCING_COLOR","	attribute vec3 instanceColor;","#endif","#ifdef USE_INSTANCING_MORPH","	uniform sampler2D morphTexture;","#endif","attribute vec3 position;","attribute vec3 normal;","attribute vec2 uv;","#ifdef USE_UV1","	attribute vec2 uv1;","#endif","#ifdef USE_UV2","	attribute vec2 uv2;","#endif","#ifdef USE_UV3","	attribute vec2 uv3;","#endif","#ifdef USE_TANGENT","	attribute vec4 tangent;","#endif","#if defined( USE_COLOR_ALPHA )","	attribute vec4 color;","#elif defined( USE_COLOR )","	attribute vec3 color;","#endif","#ifdef USE_SKINNING","	attribute vec4 skinIndex;","	attribute vec4 skinWeight;","#endif",`
`].filter(ta).join(`
`),g=[jm(t),"#define SHADER_TYPE "+t.shaderType,"#define SHADER_NAME "+t.shaderName,p,t.useFog&&t.fog?"#define USE_FOG":"",t.useFog&&t.fogExp2?"#define FOG_EXP2":"",t.alphaToCoverage?"#define ALPHA_TO_COVERAGE":"",t.map?"#define USE_MAP":"",t.matcap?"#define USE_MATCAP":"",t.envMap?"#define USE_ENVMAP":"",t.envMap?"#define "+l:"",t.envMap?"#define "+h:"",t.envMap?"#define "+d:"",t.envMapPMREM?"#define ENVMAP_MAX_LOD "+t.envMapMaxLod+".0":"",t.envMapPMREM?"#define ENVMAP_SIZE "+t.envMapSize+".0":"",t.lightMap?"#define USE_LIGHTMAP":"",t.aoMap?"#define USE_AOMAP":"",t.bumpMap?"#define USE_BUMPMAP":"",t.normalMap?"#define USE_NORMALMAP":"",t.normalMapObjectSpace?"#define USE_NORMALMAP_OBJECTSPACE":"",t.normalMapTangentSpace?"#define USE_NORMALMAP_TANGENTSPACE":"",t.packedNormalMap?"#define USE_PACKED_NORMALMAP":"",t.emissiveMap?"#define USE_EMISSIVEMAP":"",t.anisotropy?"#define USE_ANISOTROPY":"",t.anisotropyMap?"#define USE_ANISOTROPYMAP":"",t.clearcoat?"#define USE_CLEARCOAT":"",t.clearcoatMap?"#define USE_CLEARCOATMAP":"",t.clearcoatRoughnessMap?"#define USE_CLEARCOAT_ROUGHNESSMAP":"",t.clearcoatNormalMap?"#define USE_CLEARCOAT_NORMALMAP":"",t.diffuseRoughness?"#define USE_DIFFUSE_ROUGHNESS":"",t.diffuseRoughnessMap?"#define USE_DIFFUSE_ROUGHNESSMAP":"",t.dispersion?"#define USE_DISPERSION":"",t.retroreflection?"#define USE_RETROREFLECTION":"",t.iridescence?"#define USE_IRIDESCENCE":"",t.iridescenceMap?"#define USE_IRIDESCENCEMAP":"",t.iridescenceThicknessMap?"#define USE_IRIDESCENCE_THICKNESSMAP":"",t.specularMap?"#define USE_SPECULARMAP":"",t.specularColorMap?"#define USE_SPECULAR_COLORMAP":"",t.specularIntensityMap?"#define USE_SPECULAR_INTENSITYMAP":"",t.roughnessMap?"#define USE_ROUGHNESSMAP":"",t.metalnessMap?"#define USE_METALNESSMAP":"",t.alphaMap?"#define USE_ALPHAMAP":"",t.alphaTest?"#define USE_ALPHATEST":"",t.alphaHash?"#define USE_ALPHAHASH":"",t.sheen?"#define USE_SHEEN":"",t.sheenColorMap?"#define USE_SHEEN_COLORMAP":"",t.sheenRoughnessMap?"#define USE_SHEEN_ROUGHNESSMAP":"",t.transmission?"#define USE_TRANSMISSION":"",t.transmissionMap?"#define USE_TRANSMISSIONMAP":"",t.thicknessMap?"#define USE_THICKNESSMAP":"",t.vertexTangents&&t.flatShading===!1?"#define USE_TANGENT":"",t.vertexColors||t.instancingColor?"#define USE_COLOR":"",t.vertexAlphas||t.batchingColor?"#define USE_COLOR_ALPHA":"",t.vertexUv1s?"#define USE_UV1":"",t.vertexUv2s?"#define USE_UV2":"",t.vertexUv3s?"#define USE_UV3":"",t.pointsUvs?"#define USE_POINTS_UV":"",t.gradientMap?"#define USE_GRADIENTMAP":"",t.flatShading?"#define FLAT_SHADED":"",t.doubleSided?"#define DOUBLE_SIDED":"",t.flipSided?"#define FLIP_SIDED":"",t.shadowMapEnabled?"#define USE_SHADOWMAP":"",t.shadowMapEnabled?"#define "+c:"",t.premultipliedAlpha?"#define PREMULTIPLIED_ALPHA":"",t.numLightProbes>0?"#define USE_LIGHT_PROBES":"",t.decodeVideoTexture?"#define DECODE_VIDEO_TEXTURE":"",t.decodeVideoTextureEmissive?"#define DECODE_VIDEO_TEXTURE_EMISSIVE":"",t.logarithmicDepthBuffer?"#define USE_LOGARITHMIC_DEPTH_BUFFER":"",t.reversedDepthBuffer?"#define USE_REVERSED_DEPTH_BUFFER":"","uniform mat4 viewMatrix;","uniform vec3 cameraPosition;","uniform bool isOrthographic;",t.toneMapping!==wr?"#define TONE_MAPPING":"",t.toneMapping!==wr?ut.tonemapping_pars_fragment:"",t.toneMapping!==wr?A1("toneMapping",t.toneMapping):"",t.dithering?"#define DITHERING":"",t.opaque?"#define OPAQUE":"",ut.colorspace_pars_fragment,w1("linearToOutputTexel",t.outputColorSpace),R1(),t.useDepthPacking?"#define DEPTH_PACKING "+t.depthPacking:"",`
`].filter(ta).join(`
`)),o=hf(o),o=$m(o,t),o=Km(o,t),a=hf(a),a=$m(a,t),a=Km(a,t),o=Zm(o),a=Zm(a),t.isRawShaderMaterial!==!0&&(v=`#version 300 es
`,b=[f,"#define attribute in","#define varying out","#define texture2D texture"].join(`
`)+`
`+b,g=["#define varying in",t.glslVersion===Kp?"":"layout(location = 0) out highp vec4 pc_fragColor;",t.glslVersion===Kp?"":"#define gl_FragColor pc_fragColor","#define gl_FragDepthEXT gl_FragDepth","#define texture2D texture","#define textureCube texture","#define texture2DProj textureProj","#define texture2DLodEXT textureLod","#define texture2DProjLodEXT textureProjLod","#define textureCubeLodEXT textureLod","#define texture2DGradEXT textureGrad","#define texture2DProjGradEXT textureProjGrad","#define textureCubeGradEXT textureGrad"].join(`
`)+`
`+g);const S=v+b+o,M=v+g+a,E=Xm(r,r.VERTEX_SHADER,S),C=Xm(r,r.FRAGMENT_SHADER,M);r.attachShader(_,E),r.attachShader(_,C),t.index0AttributeName!==void 0?r.bindAttribLocation(_,0,t.index0AttributeName):t.hasPositionAttribute===!0&&r.bindAttribLocation(_,0,"position"),r.linkProgram(_);function A(D){if(i.debug.checkShaderErrors){const F=r.getProgramInfoLog(_)||"",V=r.getShaderInfoLog(E)||"",J=r.getShaderInfoLog(C)||"",k=F.trim(),q=V.trim(),re=J.trim();let $=!0,se=!0;if(r.getProgramParameter(_,r.LINK_STATUS)===!1)if($=!1,typeof i.debug.onShaderError=="function")i.debug.onShaderError(r,_,E,C);else{const ne=Ym(r,E,"vertex"),Z=Ym(r,C,"fragment");wt("WebGLProgram: Shader Error "+r.getError()+" - VALIDATE_STATUS "+r.getProgramParameter(_,r.VALIDATE_STATUS)+`

Material Name: `+D.name+`
Material Type: `+D.type+`

Program Info Log: `+k+`
`+ne+`
`+Z)}else k!==""?Qe("WebGLProgram: Program Info Log:",k):(q===""||re==="")&&(se=!1);se&&(D.diagnostics={runnable:$,programLog:k,vertexShader:{log:q,prefix:b},fragmentShader:{log:re,prefix:g}})}r.deleteShader(E),r.deleteShader(C),m=new Nl(r,_),T=L1(r,_)}let m;this.getUniforms=function(){return m===void 0&&A(this),m};let T;this.getAttributes=function(){return T===void 0&&A(this),T};let O=t.rendererExtensionParallelShaderCompile===!1;return this.isReady=function(){return O===!1&&(O=r.getProgramParameter(_,S1)),O},this.destroy=function(){n.releaseStatesOfProgram(this),r.deleteProgram(_),this.program=void 0},this.type=t.shaderType,this.name=t.shaderName,this.id=M1++,this.cacheKey=e,this.usedTimes=1,this.program=_,this.vertexShader=E,this.fragmentShader=C,this}let V1=0;class W1{constructor(){this.shaderCache=new Map,this.materialCache=new Map}update(e,t,n){const r=this._getShaderCacheForMaterial(e);return r.has(t)===!1&&(r.add(t),t.usedTimes++),r.has(n)===!1&&(r.add(n),n.usedTimes++),this}remove(e){const t=this.materialCache.get(e);for(const n of t)n.usedTimes--,n.usedTimes===0&&this.shaderCache.delete(n.code);return this.materialCache.delete(e),this}getVertexShaderStage(e){return this._getShaderStage(e.vertexShader)}getFragmentShaderStage(e){return this._getShaderStage(e.fragmentShader)}dispose(){this.shaderCache.clear(),this.materialCache.clear()}_getShaderCacheForMaterial(e){const t=this.materialCache;let n=t.get(e);return n===void 0&&(n=new Set,t.set(e,n)),n}_getShaderStage(e){const t=this.shaderCache;let n=t.get(e);return n===void 0&&(n=new X1(e),t.set(e,n)),n}}class X1{constructor(e){this.id=V1++,this.code=e,this.usedTimes=0}}function q1(i){return i===Ms||i===$l||i===Kl}function Y1(i,e,t,n,r,s){const o=new Xf,a=new W1,c=new Set,l=[],h=new Map,d=n.logarithmicDepthBuffer,f={MeshDepthMaterial:"depth",MeshDistanceMaterial:"distance",MeshNormalMaterial:"normal",MeshBasicMaterial:"basic",MeshLambertMaterial:"lambert",MeshPhongMaterial:"phong",MeshToonMaterial:"toon",MeshStandardMaterial:"physical",MeshPhysicalMaterial:"physical",MeshMatcapMaterial:"matcap",LineBasicMaterial:"basic",LineDashedMaterial:"dashed",PointsMaterial:"points",ShadowMaterial:"shadow",SpriteMaterial:"sprite"};function p(m){return c.add(m),m===0?"uv":`uv${m}`}function _(m,T,O,D,F,V){const J=D.fog,k=F.geometry,q=m.isMeshStandardMaterial||m.isMeshLambertMaterial||m.isMeshPhongMaterial?D.environment:null,re=m.isMeshStandardMaterial||m.isMeshLambertMaterial&&!m.envMap||m.isMeshPhongMaterial&&!m.envMap,$=e.get(m.envMap||q,re),se=f[m.type];let ne=n.precision;m.precision!==null&&(ne=n.getMaxPrecision(m.precision),ne!==m.precision&&Qe("WebGLProgram.getParameters:",m.precision,"not supported, using",ne,"instead."));const Z=k.morphAttributes.position||k.morphAttributes.normal||k.morphAttributes.color,ie=Z!==void 0?Z.length:0;let de=0;k.morphAttributes.position!==void 0&&(de=1),k.morphAttributes.normal!==void 0&&(de=2),k.morphAttributes.color!==void 0&&(de=3);let he,ae,_e,xe;if(se){const Pe=ai[se];he=Pe.vertexShader,ae=Pe.fragmentShader}else{he=m.vertexShader,ae=m.fragmentShader;const Pe=a.getVertexShaderStage(m),lt=a.getFragmentShaderStage(m);a.update(m,Pe,lt),_e=Pe.id,xe=lt.id}const me=i.getRenderTarget(),Me=i.state.buffers.depth.getReversed(),ke=F.isInstancedMesh===!0,et=F.isBatchedMesh===!0,Fe=!!m.map,rt=!!m.matcap,Xe=!!$,Ze=Xe&&$.isPMREMTexture===!0,At=!!m.aoMap,Rt=!!m.lightMap,It=!!m.bumpMap&&m.wireframe===!1,bt=!!m.normalMap,rn=!!m.displacementMap,ft=!!m.emissiveMap,Xt=!!m.metalnessMap,Bt=!!m.roughnessMap,qt=m.anisotropy>0,W=m.clearcoat>0,Ae=m.diffuseRoughness>0,Ke=m.dispersion>0,je=m.retroreflectivity>0,we=m.iridescence>0,St=m.sheen>0,Ne=m.transmission>0,Ye=qt&&!!m.anisotropyMap,u=W&&!!m.clearcoatMap,y=W&&!!m.clearcoatNormalMap,x=W&&!!m.clearcoatRoughnessMap,N=Ae&&!!m.diffuseRoughnessMap,U=we&&!!m.iridescenceMap,z=we&&!!m.iridescenceThicknessMap,K=St&&!!m.sheenColorMap,G=St&&!!m.sheenRoughnessMap,Y=!!m.specularMap,oe=!!m.specularColorMap,I=!!m.specularIntensityMap,Q=Ne&&!!m.transmissionMap,te=Ne&&!!m.thicknessMap,ye=!!m.gradientMap,pe=!!m.alphaMap,ve=m.alphaTest>0,Ee=!!m.alphaHash,Ue=!!m.extensions;let Se=wr;m.toneMapped&&(me===null||me.isXRRenderTarget===!0)&&(Se=i.toneMapping);const Ve=Ze?$.isCompressedCubeTexture?$.image[0].mipmaps:$.mipmaps:null,tt={shaderID:se,shaderType:m.type,shaderName:m.name,vertexShader:he,fragmentShader:ae,defines:m.defines,customVertexShaderID:_e,customFragmentShaderID:xe,isRawShaderMaterial:m.isRawShaderMaterial===!0,glslVersion:m.glslVersion,precision:ne,batching:et,batchingColor:et&&F._colorsTexture!==null,instancing:ke,instancingColor:ke&&F.instanceColor!==null,instancingMorph:ke&&F.morphTexture!==null,outputColorSpace:me===null?i.outputColorSpace:me.isXRRenderTarget===!0?me.texture.colorSpace:xt.workingColorSpace,alphaToCoverage:!!m.alphaToCoverage,map:Fe,matcap:rt,envMap:Xe,envMapMode:Xe&&$.mapping,envMapPMREM:Ze,envMapMaxLod:Ze?Ve.length-1:null,envMapSize:Ze?Ve[0].width:null,aoMap:At,lightMap:Rt,bumpMap:It,normalMap:bt,displacementMap:rn,emissiveMap:ft,normalMapObjectSpace:bt&&m.normalMapType===dS,normalMapTangentSpace:bt&&m.normalMapType===of,packedNormalMap:bt&&m.normalMapType===of&&q1(m.normalMap.format),metalnessMap:Xt,roughnessMap:Bt,anisotropy:qt,anisotropyMap:Ye,clearcoat:W,clearcoatMap:u,clearcoatNormalMap:y,clearcoatRoughnessMap:x,diffuseRoughness:Ae,diffuseRoughnessMap:N,dispersion:Ke,retroreflection:je,iridescence:we,iridescenceMap:U,iridescenceThicknessMap:z,sheen:St,sheenColorMap:K,sheenRoughnessMap:G,specularMap:Y,specularColorMap:oe,specularIntensityMap:I,transmission:Ne,transmissionMap:Q,thicknessMap:te,gradientMap:ye,opaque:m.transparent===!1&&m.blending===la&&m.alphaToCoverage===!1,alphaMap:pe,alphaTest:ve,alphaHash:Ee,combine:m.combine,mapUv:Fe&&p(m.map.channel),aoMapUv:At&&p(m.aoMap.channel),lightMapUv:Rt&&p(m.lightMap.channel),bumpMapUv:It&&p(m.bumpMap.channel),normalMapUv:bt&&p(m.normalMap.channel),displacementMapUv:rn&&p(m.displacementMap.channel),emissiveMapUv:ft&&p(m.emissiveMap.channel),metalnessMapUv:Xt&&p(m.metalnessMap.channel),roughnessMapUv:Bt&&p(m.roughnessMap.channel),anisotropyMapUv:Ye&&p(m.anisotropyMap.channel),clearcoatMapUv:u&&p(m.clearcoatMap.channel),clearcoatNormalMapUv:y&&p(m.clearcoatNormalMap.channel),clearcoatRoughnessMapUv:x&&p(m.clearcoatRoughnessMap.channel),diffuseRoughnessMapUv:N&&p(m.diffuseRoughnessMap.channel),iridescenceMapUv:U&&p(m.iridescenceMap.channel),iridescenceThicknessMapUv:z&&p(m.iridescenceThicknessMap.channel),sheenColorMapUv:K&&p(m.sheenColorMap.channel),sheenRoughnessMapUv:G&&p(m.sheenRoughnessMap.channel),specularMapUv:Y&&p(m.specularMap.channel),specularColorMapUv:oe&&p(m.specularColorMap.channel),specularIntensityMapUv:I&&p(m.specularIntensityMap.channel),transmissionMapUv:Q&&p(m.transmissionMap.channel),thicknessMapUv:te&&p(m.thicknessMap.channel),alphaMapUv:pe&&p(m.alphaMap.channel),vertexTangents:!!k.attributes.tangent&&(bt||qt),vertexNormals:!!k.attributes.normal,vertexColors:m.vertexColors,vertexAlphas:m.vertexColors===!0&&!!k.attributes.color&&k.attributes.color.itemSize===4,pointsUvs:F.isPoints===!0&&!!k.attributes.uv&&(Fe||pe),fog:!!J,useFog:m.fog===!0,fogExp2:!!J&&J.isFogExp2,flatShading:m.wireframe===!1&&(m.flatShading===!0||k.attributes.normal===void 0&&bt===!1&&(m.isMeshLambertMaterial||m.isMeshPhongMaterial||m.isMeshStandardMaterial||m.isMeshPhysicalMaterial)),sizeAttenuation:m.sizeAttenuation===!0,logarithmicDepthBuffer:d,reversedDepthBuffer:Me,skinning:F.isSkinnedMesh===!0,hasPositionAttribute:k.attributes.position!==void 0,morphTargets:k.morphAttributes.position!==void 0,morphNormals:k.morphAttributes.normal!==void 0,morphColors:k.morphAttributes.color!==void 0,morphTargetsCount:ie,morphTextureStride:de,numSunLights:T.sun.length,numDirLights:T.directional.length,numPointLights:T.point.length,numSpotLights:T.spot.length,numSpotLightMaps:T.spotLightMap.length,numRectAreaLights:T.rectArea.length,numHemiLights:T.hemi.length,numSunLightShadows:T.sunShadowMap.length,numDirLightShadows:T.directionalShadowMap.length,numPointLightShadows:T.pointShadowMap.length,numSpotLightShadows:T.spotShadowMap.length,numSpotLightShadowsWithMaps:T.numSpotLightShadowsWithMaps,numLightProbes:T.numLightProbes,numLightProbeGrids:V.filter(Pe=>Pe.texture!==null).length,numClippingPlanes:s.numPlanes,numClipIntersection:s.numIntersection,dithering:m.dithering,shadowMapEnabled:i.shadowMap.enabled&&O.length>0,shadowMapType:i.shadowMap.type,toneMapping:Se,decodeVideoTexture:Fe&&m.map.isVideoTexture===!0&&xt.getTransfer(m.map.colorSpace)===Ot,decodeVideoTextureEmissive:ft&&m.emissiveMap.isVideoTexture===!0&&xt.getTransfer(m.emissiveMap.colorSpace)===Ot,premultipliedAlpha:m.premultipliedAlpha,doubleSided:m.side===nr,flipSided:m.side===ci,useDepthPacking:m.depthPacking>=0,depthPacking:m.depthPacking||0,index0AttributeName:m.index0AttributeName,extensionClipCullDistance:Ue&&m.extensions.clipCullDistance===!0&&t.has("WEBGL_clip_cull_distance"),extensionMultiDraw:(Ue&&m.extensions.multiDraw===!0||et)&&t.has("WEBGL_multi_draw"),rendererExtensionParallelShaderCompile:t.has("KHR_parallel_shader_compile"),customProgramCacheKey:m.customProgramCacheKey()};return tt.vertexUv1s=c.has(1),tt.vertexUv2s=c.has(2),tt.vertexUv3s=c.has(3),c.clear(),tt}function b(m){const T=[];if(m.shaderID?T.push(m.shaderID):(T.push(m.customVertexShaderID),T.push(m.customFragmentShaderID)),m.defines!==void 0)for(const O in m.defines)T.push(O),T.push(m.defines[O]);return m.isRawShaderMaterial===!1&&(g(T,m),v(T,m),T.push(i.outputColorSpace)),T.push(m.customProgramCacheKey),T.join()}function g(m,T){m.push(T.precision),m.push(T.outputColorSpace),m.push(T.envMapMode),m.push(T.envMapPMREM),m.push(T.envMapMaxLod),m.push(T.envMapSize),m.push(T.mapUv),m.push(T.alphaMapUv),m.push(T.lightMapUv),m.push(T.aoMapUv),m.push(T.bumpMapUv),m.push(T.normalMapUv),m.push(T.displacementMapUv),m.push(T.emissiveMapUv),m.push(T.metalnessMapUv),m.push(T.roughnessMapUv),m.push(T.anisotropyMapUv),m.push(T.clearcoatMapUv),m.push(T.clearcoatNormalMapUv),m.push(T.clearcoatRoughnessMapUv),m.push(T.diffuseRoughnessMapUv),m.push(T.iridescenceMapUv),m.push(T.iridescenceThicknessMapUv),m.push(T.sheenColorMapUv),m.push(T.sheenRoughnessMapUv),m.push(T.specularMapUv),m.push(T.specularColorMapUv),m.push(T.specularIntensityMapUv),m.push(T.transmissionMapUv),m.push(T.thicknessMapUv),m.push(T.combine),m.push(T.fogExp2),m.push(T.sizeAttenuation),m.push(T.morphTargetsCount),m.push(T.numSunLights),m.push(T.numDirLights),m.push(T.numPointLights),m.push(T.numSpotLights),m.push(T.numSpotLightMaps),m.push(T.numHemiLights),m.push(T.numRectAreaLights),m.push(T.numSunLightShadows),m.push(T.numDirLightShadows),m.push(T.numPointLightShadows),m.push(T.numSpotLightShadows),m.push(T.numSpotLightShadowsWithMaps),m.push(T.numLightProbes),m.push(T.numLightProbeGrids),m.push(T.shadowMapType),m.push(T.toneMapping),m.push(T.numClippingPlanes),m.push(T.numClipIntersection),m.push(T.depthPacking)}function v(m,T){o.disableAll(),T.instancing&&o.enable(0),T.instancingColor&&o.enable(1),T.instancingMorph&&o.enable(2),T.matcap&&o.enable(3),T.envMap&&o.enable(4),T.normalMapObjectSpace&&o.enable(5),T.normalMapTangentSpace&&o.enable(6),T.clearcoat&&o.enable(7),T.iridescence&&o.enable(8),T.alphaTest&&o.enable(9),T.vertexColors&&o.enable(10),T.vertexAlphas&&o.enable(11),T.vertexUv1s&&o.enable(12),T.vertexUv2s&&o.enable(13),T.vertexUv3s&&o.enable(14),T.vertexTangents&&o.enable(15),T.anisotropy&&o.enable(16),T.alphaHash&&o.enable(17),T.batching&&o.enable(18),T.dispersion&&o.enable(19),T.retroreflection&&o.enable(24),T.diffuseRoughness&&o.enable(25),T.batchingColor&&o.enable(20),T.gradientMap&&o.enable(21),T.packedNormalMap&&o.enable(22),T.vertexNormals&&o.enable(23),m.push(o.mask),o.disableAll(),T.fog&&o.enable(0),T.useFog&&o.enable(1),T.flatShading&&o.enable(2),T.logarithmicDepthBuffer&&o.enable(3),T.reversedDepthBuffer&&o.enable(4),T.skinning&&o.enable(5),T.morphTargets&&o.enable(6),T.morphNormals&&o.enable(7),T.morphColors&&o.enable(8),T.premultipliedAlpha&&o.enable(9),T.shadowMapEnabled&&o.enable(10),T.doubleSided&&o.enable(11),T.flipSided&&o.enable(12),T.useDepthPacking&&o.enable(13),T.dithering&&o.enable(14),T.transmission&&o.enable(15),T.sheen&&o.enable(16),T.opaque&&o.enable(17),T.pointsUvs&&o.enable(18),T.decodeVideoTexture&&o.enable(19),T.decodeVideoTextureEmissive&&o.enable(20),T.alphaToCoverage&&o.enable(21),T.numLightProbeGrids>0&&o.enable(22),T.hasPositionAttribute&&o.enable(23),m.push(o.mask)}function S(m){const T=f[m.type];let O;if(T){const D=ai[T];O=Kf.clone(D.uniforms)}else O=m.uniforms;return O}function M(m,T){let O=h.get(T);return O!==void 0?++O.usedTimes:(O=new G1(i,T,m,r),l.push(O),h.set(T,O)),O}function E(m){if(--m.usedTimes===0){const T=l.indexOf(m);l[T]=l[l.length-1],l.pop(),h.delete(m.cacheKey),m.destroy()}}function C(m){a.remove(m)}function A(){a.dispose()}return{getParameters:_,getProgramCacheKey:b,getUniforms:S,acquireProgram:M,releaseProgram:E,releaseShaderCache:C,programs:l,dispose:A}}function $1(){let i=new WeakMap;function e(o){return i.has(o)}function t(o){let a=i.get(o);return a===void 0&&(a={},i.set(o,a)),a}function n(o){i.delete(o)}function r(o,a,c){i.get(o)[a]=c}function s(){i=new WeakMap}return{has:e,get:t,remove:n,update:r,dispose:s}}function K1(i,e){return i.groupOrder!==e.groupOrder?i.groupOrder-e.groupOrder:i.renderOrder!==e.renderOrder?i.renderOrder-e.renderOrder:i.material.id!==e.material.id?i.material.id-e.material.id:i.materialVariant!==e.materialVariant?i.materialVariant-e.materialVariant:i.z!==e.z?i.z-e.z:i.id-e.id}function Jm(i,e){return i.groupOrder!==e.groupOrder?i.groupOrder-e.groupOrder:i.renderOrder!==e.renderOrder?i.renderOrder-e.renderOrder:i.z!==e.z?e.z-i.z:i.id-e.id}function Qm(){const i=[];let e=0;const t=[],n=[],r=[];function s(){e=0,t.length=0,n.length=0,r.length=0}function o(f){let p=0;return f.isInstancedMesh&&(p+=2),f.isSkinnedMesh&&(p+=1),p}function a(f,p,_,b,g,v){let S=i[e];return S===void 0?(S={id:f.id,object:f,geometry:p,material:_,materialVariant:o(f),groupOrder:b,renderOrder:f.renderOrder,z:g,group:v},i[e]=S):(S.id=f.id,S.object=f,S.geometry=p,S.material=_,S.materialVariant=o(f),S.groupOrder=b,S.renderOrder=f.renderOrder,S.z=g,S.group=v),e++,S}function c(f,p,_,b,g,v,S){S.reversedDepth===!0&&(g=-g);const M=a(f,p,_,b,g,v);_.transmission>0?n.push(M):_.transparent===!0?r.push(M):t.push(M)}function l(f,p,_,b,g,v){const S=a(f,p,_,b,g,v);_.transmission>0?n.unshift(S):_.transparent===!0?r.unshift(S):t.unshift(S)}function h(f,p){t.length>1&&t.sort(f||K1),n.length>1&&n.sort(p||Jm),r.length>1&&r.sort(p||Jm)}function d(){for(let f=e,p=i.length;f<p;f++){const _=i[f];if(_.id===null)break;_.id=null,_.object=null,_.geometry=null,_.material=null,_.group=null}}return{opaque:t,transmissive:n,transparent:r,init:s,push:c,unshift:l,finish:d,sort:h}}function Z1(){let i=new WeakMap;function e(n,r){const s=i.get(n);let o;return s===void 0?(o=new Qm,i.set(n,[o])):r>=s.length?(o=new Qm,s.push(o)):o=s[r],o}function t(){i=new WeakMap}return{get:e,dispose:t}}function j1(){const i={};return{get:function(e){if(i[e.id]!==void 0)return i[e.id];let t;switch(e.type){case"SunLight":case"DirectionalLight":t={direction:new X,color:new ht};break;case"SpotLight":t={position:new X,direction:new X,color:new ht,distance:0,coneCos:0,penumbraCos:0,decay:0};break;case"PointLight":t={position:new X,color:new ht,distance:0,decay:0};break;case"HemisphereLight":t={direction:new X,skyColor:new ht,groundColor:new ht};break;case"RectAreaLight":t={color:new ht,position:new X,halfWidth:new X,halfHeight:new X};break}return i[e.id]=t,t}}}function J1(){const i={};return{get:function(e){if(i[e.id]!==void 0)return i[e.id];let t;switch(e.type){case"SunLight":case"DirectionalLight":t={shadowIntensity:1,shadowBias:0,shadowNormalBias:0,shadowRadius:1,shadowMapSize:new nt};break;case"SpotLight":t={shadowIntensity:1,shadowBias:0,shadowNormalBias:0,shadowRadius:1,shadowMapSize:new nt};break;case"PointLight":t={shadowIntensity:1,shadowBias:0,shadowNormalBias:0,shadowRadius:1,shadowMapSize:new nt,shadowCameraNear:1,shadowCameraFar:1e3};break}return i[e.id]=t,t}}}let Q1=0;function eT(i,e){return(e.castShadow?2:0)-(i.castShadow?2:0)+(e.map?1:0)-(i.map?1:0)}function tT(i){const e=new j1,t=J1(),n={version:0,hash:{sunLength:-1,directionalLength:-1,pointLength:-1,spotLength:-1,rectAreaLength:-1,hemiLength:-1,numSunShadows:-1,numDirectionalShadows:-1,numPointShadows:-1,numSpotShadows:-1,numSpotMaps:-1,numLightProbes:-1},ambient:[0,0,0],probe:[],sun:[],sunShadow:[],sunShadowMap:[],sunShadowMatrix:[],sunShadowCascade:[],directional:[],directionalShadow:[],directionalShadowMap:[],directionalShadowMatrix:[],spot:[],spotLightMap:[],spotShadow:[],spotShadowMap:[],spotLightMatrix:[],rectArea:[],rectAreaLTC1:null,rectAreaLTC2:null,point:[],pointShadow:[],pointShadowMap:[],pointShadowMatrix:[],hemi:[],numSpotLightShadowsWithMaps:0,numLightProbes:0};for(let l=0;l<9;l++)n.probe.push(new X);const r=new X,s=new yt,o=new yt;function a(l){let h=0,d=0,f=0;for(let V=0;V<9;V++)n.probe[V].set(0,0,0);let p=0,_=0,b=0,g=0,v=0,S=0,M=0,E=0,C=0,A=0,m=0,T=0,O=0,D=0;l.sort(eT);for(let V=0,J=l.length;V<J;V++){const k=l[V],q=k.color,re=k.intensity,$=k.distance;let se=null;if(k.shadow&&k.shadow.map&&(k.shadow.map.texture.format===Ms?se=k.shadow.map.texture:se=k.shadow.map.depthTexture||k.shadow.map.texture),k.isAmbientLight)h+=q.r*re,d+=q.g*re,f+=q.b*re;else if(k.isLightProbe){for(let ne=0;ne<9;ne++)n.probe[ne].addScaledVector(k.sh.coefficients[ne],re);D++}else if(k.isSunLight){const ne=e.get(k);if(ne.color.copy(k.color).multiplyScalar(k.intensity),k.castShadow){const Z=k.shadow,ie=t.get(k);ie.shadowIntensity=Z.intensity,ie.shadowBias=Z.bias,ie.shadowNormalBias=Z.normalBias,ie.shadowRadius=Z.radius,ie.shadowMapSize.copy(Z.mapSize).multiply(Z.getFrameExtents()),n.sunShadow[_]=ie,n.sunShadowMap[_]=se;const de=Z.getViewportCount();for(let he=0;he<de;he++)n.sunShadowMatrix[b+he]=Z.getMatrix(he),n.sunShadowCascade[b+he]=Z._cascadeData[he];b+=de,_++}n.sun[p]=ne,p++}else if(k.isDirectionalLight){const ne=e.get(k);if(ne.color.copy(k.color).multiplyScalar(k.intensity),k.castShadow){const Z=k.shadow,ie=t.get(k);ie.shadowIntensity=Z.intensity,ie.shadowBias=Z.bias,ie.shadowNormalBias=Z.normalBias,ie.shadowRadius=Z.radius,ie.shadowMapSize=Z.mapSize,n.directionalShadow[g]=ie,n.directionalShadowMap[g]=se,n.directionalShadowMatrix[g]=k.shadow.matrix,C++}n.directional[g]=ne,g++}else if(k.isSpotLight){const ne=e.get(k);ne.position.setFromMatrixPosition(k.matrixWorld),ne.color.copy(q).multiplyScalar(re),ne.distance=$,ne.coneCos=Math.cos(k.angle),ne.penumbraCos=Math.cos(k.angle*(1-k.penumbra)),ne.decay=k.decay,n.spot[S]=ne;const Z=k.shadow;if(k.map&&(n.spotLightMap[T]=k.map,T++,Z.updateMatrices(k),k.castShadow&&O++),n.spotLightMatrix[S]=Z.matrix,k.castShadow){const ie=t.get(k);ie.shadowIntensity=Z.intensity,ie.shadowBias=Z.bias,ie.shadowNormalBias=Z.normalBias,ie.shadowRadius=Z.radius,ie.shadowMapSize=Z.mapSize,n.spotShadow[S]=ie,n.spotShadowMap[S]=se,m++}S++}else if(k.isRectAreaLight){const ne=e.get(k);ne.color.copy(q).multiplyScalar(re),ne.halfWidth.set(k.width*.5,0,0),ne.halfHeight.set(0,k.height*.5,0),n.rectArea[M]=ne,M++}else if(k.isPointLight){const ne=e.get(k);if(ne.color.copy(k.color).multiplyScalar(k.intensity),ne.distance=k.distance,ne.decay=k.decay,k.castShadow){const Z=k.shadow,ie=t.get(k);ie.shadowIntensity=Z.intensity,ie.shadowBias=Z.bias,ie.shadowNormalBias=Z.normalBias,ie.shadowRadius=Z.radius,ie.shadowMapSize=Z.mapSize,ie.shadowCameraNear=Z.camera.near,ie.shadowCameraFar=Z.camera.far,n.pointShadow[v]=ie,n.pointShadowMap[v]=se,n.pointShadowMatrix[v]=k.shadow.matrix,A++}n.point[v]=ne,v++}else if(k.isHemisphereLight){const ne=e.get(k);ne.skyColor.copy(k.color).multiplyScalar(re),ne.groundColor.copy(k.groundColor).multiplyScalar(re),n.hemi[E]=ne,E++}}M>0&&(i.has("OES_texture_float_linear")===!0?(n.rectAreaLTC1=De.LTC_FLOAT_1,n.rectAreaLTC2=De.LTC_FLOAT_2):(n.rectAreaLTC1=De.LTC_HALF_1,n.rectAreaLTC2=De.LTC_HALF_2)),n.ambient[0]=h,n.ambient[1]=d,n.ambient[2]=f;const F=n.hash;(F.sunLength!==p||F.directionalLength!==g||F.pointLength!==v||F.spotLength!==S||F.rectAreaLength!==M||F.hemiLength!==E||F.numSunShadows!==_||F.numDirectionalShadows!==C||F.numPointShadows!==A||F.numSpotShadows!==m||F.numSpotMaps!==T||F.numLightProbes!==D)&&(n.sun.length=p,n.directional.length=g,n.spot.length=S,n.rectArea.length=M,n.point.length=v,n.hemi.length=E,n.sunShadow.length=_,n.sunShadowMap.length=_,n.sunShadowMatrix.length=b,n.sunShadowCascade.length=b,n.directionalShadow.length=C,n.directionalShadowMap.length=C,n.directionalShadowMatrix.length=C,n.pointShadow.length=A,n.pointShadowMap.length=A,n.pointShadowMatrix.length=A,n.spotShadow.length=m,n.spotShadowMap.length=m,n.spotLightMatrix.length=m+T-O,n.spotLightMap.length=T,n.numSpotLightShadowsWithMaps=O,n.numLightProbes=D,F.sunLength=p,F.directionalLength=g,F.pointLength=v,F.spotLength=S,F.rectAreaLength=M,F.hemiLength=E,F.numSunShadows=_,F.numDirectionalShadows=C,F.numPointShadows=A,F.numSpotShadows=m,F.numSpotMaps=T,F.numLightProbes=D,n.version=Q1++)}function c(l,h){let d=0,f=0,p=0,_=0,b=0,g=0;const v=h.matrixWorldInverse;for(let S=0,M=l.length;S<M;S++){const E=l[S];if(E.isSunLight){const C=n.sun[d];C.direction.setFromMatrixPosition(E.matrixWorld),C.direction.transformDirection(v),d++}else if(E.isDirectionalLight){const C=n.directional[f];C.direction.setFromMatrixPosition(E.matrixWorld),r.setFromMatrixPosition(E.target.matrixWorld),C.direction.sub(r),C.direction.transformDirection(v),f++}else if(E.isSpotLight){const C=n.spot[_];C.position.setFromMatrixPosition(E.matrixWorld),C.position.applyMatrix4(v),C.direction.setFromMatrixPosition(E.matrixWorld),r.setFromMatrixPosition(E.target.matrixWorld),C.direction.sub(r),C.direction.transformDirection(v),_++}else if(E.isRectAreaLight){const C=n.rectArea[b];C.position.setFromMatrixPosition(E.matrixWorld),C.position.applyMatrix4(v),o.identity(),s.copy(E.matrixWorld),s.premultiply(v),o.extractRotation(s),C.halfWidth.set(E.width*.5,0,0),C.halfHeight.set(0,E.height*.5,0),C.halfWidth.applyMatrix4(o),C.halfHeight.applyMatrix4(o),b++}else if(E.isPointLight){const C=n.point[p];C.position.setFromMatrixPosition(E.matrixWorld),C.position.applyMatrix4(v),p++}else if(E.isHemisphereLight){const C=n.hemi[g];C.direction.setFromMatrixPosition(E.matrixWorld),C.direction.transformDirection(v),g++}}}return{setup:a,setupView:c,state:n}}function eg(i){const e=new tT(i),t=[],n=[],r=[];function s(d){h.camera=d,t.length=0,n.length=0,r.length=0}function o(d){d.isLightProbeGrid?r.push(d):t.push(d)}function a(d){n.push(d)}function c(){e.setup(t),r.sort((d,f)=>d.priority-f.priority||d.id-f.id)}function l(d){e.setupView(t,d)}const h={lightsArray:t,shadowsArray:n,lightProbeGridArray:r,camera:null,lights:e,transmissionRenderTarget:{},textureUnits:0};return{init:s,state:h,setupLights:c,setupLightsView:l,pushLight:o,pushShadow:a}}function nT(i){let e=new WeakMap;function t(r,s=0){const o=e.get(r);let a;return o===void 0?(a=new eg(i),e.set(r,[a])):s>=o.length?(a=new eg(i),o.push(a)):a=o[s],a}function n(){e=new WeakMap}return{get:t,dispose:n}}const iT=`void main() {
	gl_Position = vec4( position, 1.0 );
}`,rT=`uniform sampler2D shadow_pass;
uniform vec2 resolution;
uniform float radius;
void main() {
	const float samples = float( VSM_SAMPLES );
	float mean = 0.0;
	float squared_mean = 0.0;
	float uvStride = samples <= 1.0 ? 0.0 : 2.0 / ( samples - 1.0 );
	float uvStart = samples <= 1.0 ? 0.0 : - 1.0;
	for ( float i = 0.0; i < samples; i ++ ) {
		float uvOffset = uvStart + i * uvStride;
		#ifdef HORIZONTAL_PASS
			vec2 distribution = texture2D( shadow_pass, ( gl_FragCoord.xy + vec2( uvOffset, 0.0 ) * radius ) / resolution ).rg;
			mean += distribution.x;
			squared_mean += distribution.y * distribution.y + distribution.x * distribution.x;
		#else
			float depth = texture2D( shadow_pass, ( gl_FragCoord.xy + vec2( 0.0, uvOffset ) * radius ) / resolution ).r;
			mean += depth;
			squared_mean += depth * depth;
		#endif
	}
	mean = mean / samples;
	squared_mean = squared_mean / samples;
	float std_dev = sqrt( max( 0.0, squared_mean - mean * mean ) );
	gl_FragColor = vec4( mean, std_dev, 0.0, 1.0 );
}`,sT=[new X(1,0,0),new X(-1,0,0),new X(0,1,0),new X(0,-1,0),new X(0,0,1),new X(0,0,-1)],oT=[new X(0,-1,0),new X(0,-1,0),new X(0,0,1),new X(0,0,-1),new X(0,-1,0),new X(0,-1,0)],tg=new yt,Xo=new X,qu=new X;function aT(i,e,t){let n=new va;const r=new nt,s=new nt,o=new Wt,a=new mM,c=new gM,l={},h=t.maxTextureSize,d={[Ss]:ci,[ci]:Ss,[nr]:nr},f=new Qr({defines:{VSM_SAMPLES:8},uniforms:{shadow_pass:{value:null},resolution:{value:new nt},radius:{value:4}},vertexShader:iT,fragmentShader:rT}),p=f.clone();p.defines.HORIZONTAL_PASS=1;const _=new hn;_.setAttribute("position",new Ci(new Float32Array([-1,-1,.5,3,-1,.5,-1,3,.5]),3));const b=new ze(_,f),g=this;this.enabled=!1,this.autoUpdate=!0,this.needsUpdate=!1,this.type=Rl;let v=this.type;this.render=function(A,m,T){if(g.enabled===!1||g.autoUpdate===!1&&g.needsUpdate===!1||A.length===0)return;this.type===Wy&&(Qe("WebGLShadowMap: PCFSoftShadowMap has been removed. Using PCFShadowMap instead."),this.type=Rl);const O=i.getRenderTarget(),D=i.getActiveCubeFace(),F=i.getActiveMipmapLevel(),V=i.state;V.setBlending(uo),V.buffers.depth.getReversed()===!0?V.buffers.color.setClear(0,0,0,0):V.buffers.color.setClear(1,1,1,1),V.buffers.depth.setTest(!0),V.setScissorTest(!1);const J=v!==this.type;J&&m.traverse(function(k){k.material&&(Array.isArray(k.material)?k.material.forEach(q=>q.needsUpdate=!0):k.material.needsUpdate=!0)});for(let k=0,q=A.length;k<q;k++){const re=A[k],$=re.shadow;if($===void 0){Qe("WebGLShadowMap:",re,"has no shadow.");continue}if($.autoUpdate===!1&&$.needsUpdate===!1)continue;r.copy($.mapSize);const se=$.getFrameExtents();r.multiply(se),s.copy($.mapSize),(r.x>h||r.y>h)&&(r.x>h&&(s.x=Math.floor(h/se.x),r.x=s.x*se.x,$.mapSize.x=s.x),r.y>h&&(s.y=Math.floor(h/se.y),r.y=s.y*se.y,$.mapSize.y=s.y));const ne=i.state.buffers.depth.getReversed();if($.camera._reversedDepth=ne,$.map===null||J===!0){if($.map!==null&&($.map.depthTexture!==null&&($.map.depthTexture.dispose(),$.map.depthTexture=null),$.map.dispose()),this.type===ea){if(re.isPointLight){Qe("WebGLShadowMap: VSM shadow maps are not supported for PointLights. Use PCF or BasicShadowMap instead.");continue}$.map=new sr(r.x,r.y,{format:Ms,type:lr,minFilter:li,magFilter:li,generateMipmaps:!1}),$.map.texture.name=re.name+".shadowMap",$.map.depthTexture=new yo(r.x,r.y,zi),$.map.depthTexture.name=re.name+".shadowMapDepth",$.map.depthTexture.format=Jr,$.map.depthTexture.compareFunction=null,$.map.depthTexture.minFilter=Hn,$.map.depthTexture.magFilter=Hn}else re.isPointLight?($.map=new Zf(r.x),$.map.depthTexture=new g0(r.x,ar)):($.map=new sr(r.x,r.y),$.map.depthTexture=new yo(r.x,r.y,ar)),$.map.depthTexture.name=re.name+".shadowMap",$.map.depthTexture.format=Jr,this.type===Rl?($.map.depthTexture.compareFunction=ne?i0:n0,$.map.depthTexture.minFilter=li,$.map.depthTexture.magFilter=li):($.map.depthTexture.compareFunction=null,$.map.depthTexture.minFilter=Hn,$.map.depthTexture.magFilter=Hn);$.camera.updateProjectionMatrix()}$.map.isWebGLCubeRenderTarget!==!0&&($.map.width!==r.x||$.map.height!==r.y)&&$.map.setSize(r.x,r.y);const Z=$.map.isWebGLCubeRenderTarget?6:$.getViewportCount();re.isPointLight!==!0&&$.updateMatrices(re,T);const ie=($.camera.layers.mask&4294967294)!==0?$.camera.layers:T.layers;for(let de=0;de<Z;de++){const he=$.getCamera(de);if(re.isPointLight){const ae=$.camera,_e=$.matrix,xe=re.distance||ae.far;xe!==ae.far&&(ae.far=xe,ae.updateProjectionMatrix()),Xo.setFromMatrixPosition(re.matrixWorld),ae.position.copy(Xo),qu.copy(ae.position),qu.add(sT[de]),ae.up.copy(oT[de]),ae.lookAt(qu),ae.updateMatrixWorld(),_e.makeTranslation(-Xo.x,-Xo.y,-Xo.z),tg.multiplyMatrices(ae.projectionMatrix,ae.matrixWorldInverse),$._frustum.setFromProjectionMatrix(tg,ae.coordinateSystem,ae.reversedDepth)}if($.map.isWebGLCubeRenderTarget)i.setRenderTarget($.map,de),i.clear();else{de===0&&(i.setRenderTarget($.map),i.clear());const ae=$.getViewport(de);o.set(s.x*ae.x,s.y*ae.y,s.x*ae.z,s.y*ae.w),V.viewport(o)}n=$.getFrustum(de),E(m,T,he,re,ie,this.type)}$.isPointLightShadow!==!0&&this.type===ea&&S($,T),$.needsUpdate=!1}v=this.type,g.needsUpdate=!1,i.setRenderTarget(O,D,F)};function S(A,m){const T=e.update(b);f.defines.VSM_SAMPLES!==A.blurSamples&&(f.defines.VSM_SAMPLES=A.blurSamples,p.defines.VSM_SAMPLES=A.blurSamples,f.needsUpdate=!0,p.needsUpdate=!0),A.mapPass===null?A.mapPass=new sr(r.x,r.y,{format:Ms,type:lr}):(A.mapPass.width!==A.map.width||A.mapPass.height!==A.map.height)&&A.mapPass.setSize(A.map.width,A.map.height),f.uniforms.shadow_pass.value=A.map.depthTexture,f.uniforms.resolution.value.set(A.map.width,A.map.height),f.uniforms.radius.value=A.radius,i.setRenderTarget(A.mapPass),i.clear(),i.renderBufferDirect(m,null,T,f,b,null),p.uniforms.shadow_pass.value=A.mapPass.texture,p.uniforms.resolution.value.set(A.map.width,A.map.height),p.uniforms.radius.value=A.radius,i.setRenderTarget(A.map),i.clear(),i.renderBufferDirect(m,null,T,p,b,null)}function M(A,m,T,O){let D=null;const F=T.isPointLight===!0?A.customDistanceMaterial:A.customDepthMaterial;if(F!==void 0)D=F;else if(D=T.isPointLight===!0?c:a,i.localClippingEnabled&&m.clipShadows===!0&&Array.isArray(m.clippingPlanes)&&m.clippingPlanes.length!==0||m.displacementMap&&m.displacementScale!==0||m.alphaMap&&m.alphaTest>0||m.map&&m.alphaTest>0||m.alphaToCoverage===!0){const V=D.uuid,J=m.uuid;let k=l[V];k===void 0&&(k={},l[V]=k);let q=k[J];q===void 0&&(q=D.clone(),k[J]=q,m.addEventListener("dispose",C)),D=q}if(D.visible=m.visible,D.wireframe=m.wireframe,O===ea?D.side=m.shadowSide!==null?m.shadowSide:m.side:D.side=m.shadowSide!==null?m.shadowSide:d[m.side],D.alphaMap=m.alphaMap,D.alphaTest=m.alphaToCoverage===!0?.5:m.alphaTest,D.map=m.map,D.clipShadows=m.clipShadows,D.clippingPlanes=m.clippingPlanes,D.clipIntersection=m.clipIntersection,D.displacementMap=m.displacementMap,D.displacementScale=m.displacementScale,D.displacementBias=m.displacementBias,D.wireframeLinewidth=m.wireframeLinewidth,D.linewidth=m.linewidth,T.isPointLight===!0&&D.isMeshDistanceMaterial===!0){const V=i.properties.get(D);V.light=T}return D}function E(A,m,T,O,D,F){if(A.visible===!1)return;if(A.layers.test(D)&&(A.isMesh||A.isLine||A.isPoints)&&(A.castShadow||A.receiveShadow&&F===ea)&&(!A.frustumCulled||A.intersectsFrustum(n))){A.modelViewMatrix.multiplyMatrices(T.matrixWorldInverse,A.matrixWorld);const k=e.update(A),q=A.material;if(Array.isArray(q)){const re=k.groups;for(let $=0,se=re.length;$<se;$++){const ne=re[$],Z=q[ne.materialIndex];if(Z&&Z.visible){const ie=M(A,Z,O,F);A.onBeforeShadow(i,A,m,T,k,ie,ne),i.renderBufferDirect(T,null,k,ie,A,ne),A.onAfterShadow(i,A,m,T,k,ie,ne)}}}else if(q.visible){const re=M(A,q,O,F);A.onBeforeShadow(i,A,m,T,k,re,null),i.renderBufferDirect(T,null,k,re,A,null),A.onAfterShadow(i,A,m,T,k,re,null)}}const J=A.children;for(let k=0,q=J.length;k<q;k++)E(J[k],m,T,O,D,F)}function C(A){A.target.removeEventListener("dispose",C);for(const T in l){const O=l[T],D=A.target.uuid;D in O&&(O[D].dispose(),delete O[D])}}}function lT(i,e){function t(){let I=!1;const Q=new Wt;let te=null;const ye=new Wt(0,0,0,0);return{setMask:function(pe){te!==pe&&!I&&(i.colorMask(pe,pe,pe,pe),te=pe)},setLocked:function(pe){I=pe},setClear:function(pe,ve,Ee,Ue,Se){Se===!0&&(pe*=Ue,ve*=Ue,Ee*=Ue),Q.set(pe,ve,Ee,Ue),ye.equals(Q)===!1&&(i.clearColor(pe,ve,Ee,Ue),ye.copy(Q))},reset:function(){I=!1,te=null,ye.set(-1,0,0,0)}}}function n(){let I=!1,Q=!1,te=null,ye=null,pe=null;return{setReversed:function(ve){if(Q!==ve){const Ee=e.get("EXT_clip_control");ve?Ee.clipControlEXT(Ee.LOWER_LEFT_EXT,Ee.ZERO_TO_ONE_EXT):Ee.clipControlEXT(Ee.LOWER_LEFT_EXT,Ee.NEGATIVE_ONE_TO_ONE_EXT),Q=ve;const Ue=pe;pe=null,this.setClear(Ue)}},getReversed:function(){return Q},setTest:function(ve){ve?Me(i.DEPTH_TEST):ke(i.DEPTH_TEST)},setMask:function(ve){te!==ve&&!I&&(i.depthMask(ve),te=ve)},setFunc:function(ve){if(Q&&(ve=bS[ve]),ye!==ve){switch(ve){case yh:i.depthFunc(i.NEVER);break;case Sh:i.depthFunc(i.ALWAYS);break;case Mh:i.depthFunc(i.LESS);break;case da:i.depthFunc(i.LEQUAL);break;case bh:i.depthFunc(i.EQUAL);break;case Eh:i.depthFunc(i.GEQUAL);break;case wh:i.depthFunc(i.GREATER);break;case Th:i.depthFunc(i.NOTEQUAL);break;default:i.depthFunc(i.LEQUAL)}ye=ve}},setLocked:function(ve){I=ve},setClear:function(ve){pe!==ve&&(pe=ve,Q&&(ve=1-ve),i.clearDepth(ve))},reset:function(){I=!1,te=null,ye=null,pe=null,Q=!1}}}function r(){let I=!1,Q=null,te=null,ye=null,pe=null,ve=null,Ee=null,Ue=null,Se=null;return{setTest:function(Ve){I||(Ve?Me(i.STENCIL_TEST):ke(i.STENCIL_TEST))},setMask:function(Ve){Q!==Ve&&!I&&(i.stencilMask(Ve),Q=Ve)},setFunc:function(Ve,tt,Pe){(te!==Ve||ye!==tt||pe!==Pe)&&(i.stencilFunc(Ve,tt,Pe),te=Ve,ye=tt,pe=Pe)},setOp:function(Ve,tt,Pe){(ve!==Ve||Ee!==tt||Ue!==Pe)&&(i.stencilOp(Ve,tt,Pe),ve=Ve,Ee=tt,Ue=Pe)},setLocked:function(Ve){I=Ve},setClear:function(Ve){Se!==Ve&&(i.clearStencil(Ve),Se=Ve)},reset:function(){I=!1,Q=null,te=null,ye=null,pe=null,ve=null,Ee=null,Ue=null,Se=null}}}const s=new t,o=new n,a=new r;let c={};const l=new WeakMap;let h={},d={},f={},p=new WeakMap,_=[],b=null,g=!1,v=null,S=null,M=null,E=null,C=null,A=null,m=null,T=new ht(0,0,0),O=0,D=!1,F=null,V=null,J=null,k=null,q=null;const re=i.getParameter(i.MAX_COMBINED_TEXTURE_IMAGE_UNITS);let $=!1,se=0;const ne=i.getParameter(i.VERSION);ne.indexOf("WebGL")!==-1?(se=parseFloat(/^WebGL (\d)/.exec(ne)[1]),$=se>=1):ne.indexOf("OpenGL ES")!==-1&&(se=parseFloat(/^OpenGL ES (\d)/.exec(ne)[1]),$=se>=2);let Z=null,ie={};const de=i.getParameter(i.SCISSOR_BOX),he=i.getParameter(i.VIEWPORT),ae=new Wt().fromArray(de),_e=new Wt().fromArray(he);function xe(I,Q,te,ye){const pe=new Uint8Array(4),ve=i.createTexture();i.bindTexture(I,ve),i.texParameteri(I,i.TEXTURE_MIN_FILTER,i.NEAREST),i.texParameteri(I,i.TEXTURE_MAG_FILTER,i.NEAREST);for(let Ee=0;Ee<te;Ee++)I===i.TEXTURE_3D||I===i.TEXTURE_2D_ARRAY?i.texImage3D(Q,0,i.RGBA,1,1,ye,0,i.RGBA,i.UNSIGNED_BYTE,pe):i.texImage2D(Q+Ee,0,i.RGBA,1,1,0,i.RGBA,i.UNSIGNED_BYTE,pe);return ve}const me={};me[i.TEXTURE_2D]=xe(i.TEXTURE_2D,i.TEXTURE_2D,1),me[i.TEXTURE_CUBE_MAP]=xe(i.TEXTURE_CUBE_MAP,i.TEXTURE_CUBE_MAP_POSITIVE_X,6),me[i.TEXTURE_2D_ARRAY]=xe(i.TEXTURE_2D_ARRAY,i.TEXTURE_2D_ARRAY,1,1),me[i.TEXTURE_3D]=xe(i.TEXTURE_3D,i.TEXTURE_3D,1,1),s.setClear(0,0,0,1),o.setClear(1),a.setClear(0),Me(i.DEPTH_TEST),o.setFunc(da),It(!1),bt(Xp),Me(i.CULL_FACE),At(uo);function Me(I){h[I]!==!0&&(i.enable(I),h[I]=!0)}function ke(I){h[I]!==!1&&(i.disable(I),h[I]=!1)}function et(I,Q){return f[I]!==Q?(i.bindFramebuffer(I,Q),f[I]=Q,I===i.DRAW_FRAMEBUFFER&&(f[i.FRAMEBUFFER]=Q),I===i.FRAMEBUFFER&&(f[i.DRAW_FRAMEBUFFER]=Q),!0):!1}function Fe(I,Q){let te=_,ye=!1;if(I){te=p.get(Q),te===void 0&&(te=[],p.set(Q,te));const pe=I.textures;if(te.length!==pe.length||te[0]!==i.COLOR_ATTACHMENT0){for(let ve=0,Ee=pe.length;ve<Ee;ve++)te[ve]=i.COLOR_ATTACHMENT0+ve;te.length=pe.length,ye=!0}}else te[0]!==i.BACK&&(te[0]=i.BACK,ye=!0);ye&&i.drawBuffers(te)}function rt(I){return b!==I?(i.useProgram(I),b=I,!0):!1}const Xe={[no]:i.FUNC_ADD,[qy]:i.FUNC_SUBTRACT,[Yy]:i.FUNC_REVERSE_SUBTRACT};Xe[$y]=i.MIN,Xe[Ky]=i.MAX;const Ze={[Zy]:i.ZERO,[jy]:i.ONE,[Jy]:i.SRC_COLOR,[z_]:i.SRC_ALPHA,[rS]:i.SRC_ALPHA_SATURATE,[nS]:i.DST_COLOR,[eS]:i.DST_ALPHA,[Qy]:i.ONE_MINUS_SRC_COLOR,[H_]:i.ONE_MINUS_SRC_ALPHA,[iS]:i.ONE_MINUS_DST_COLOR,[tS]:i.ONE_MINUS_DST_ALPHA,[sS]:i.CONSTANT_COLOR,[oS]:i.ONE_MINUS_CONSTANT_COLOR,[aS]:i.CONSTANT_ALPHA,[lS]:i.ONE_MINUS_CONSTANT_ALPHA};function At(I,Q,te,ye,pe,ve,Ee,Ue,Se,Ve){if(I===uo){g===!0&&(ke(i.BLEND),g=!1);return}if(g===!1&&(Me(i.BLEND),g=!0),I!==Xy){if(I!==v||Ve!==D){if((S!==no||C!==no)&&(i.blendEquation(i.FUNC_ADD),S=no,C=no),Ve)switch(I){case la:i.blendFuncSeparate(i.ONE,i.ONE_MINUS_SRC_ALPHA,i.ONE,i.ONE_MINUS_SRC_ALPHA);break;case qp:i.blendFunc(i.ONE,i.ONE);break;case Yp:i.blendFuncSeparate(i.ZERO,i.ONE_MINUS_SRC_COLOR,i.ZERO,i.ONE);break;case $p:i.blendFuncSeparate(i.DST_COLOR,i.ONE_MINUS_SRC_ALPHA,i.ZERO,i.ONE);break;default:wt("WebGLState: Invalid blending: ",I);break}else switch(I){case la:i.blendFuncSeparate(i.SRC_ALPHA,i.ONE_MINUS_SRC_ALPHA,i.ONE,i.ONE_MINUS_SRC_ALPHA);break;case qp:i.blendFuncSeparate(i.SRC_ALPHA,i.ONE,i.ONE,i.ONE);break;case Yp:wt("WebGLState: SubtractiveBlending requires material.premultipliedAlpha = true");break;case $p:wt("WebGLState: MultiplyBlending requires material.premultipliedAlpha = true");break;default:wt("WebGLState: Invalid blending: ",I);break}M=null,E=null,A=null,m=null,T.set(0,0,0),O=0,v=I,D=Ve}return}pe=pe||Q,ve=ve||te,Ee=Ee||ye,(Q!==S||pe!==C)&&(i.blendEquationSeparate(Xe[Q],Xe[pe]),S=Q,C=pe),(te!==M||ye!==E||ve!==A||Ee!==m)&&(i.blendFuncSeparate(Ze[te],Ze[ye],Ze[ve],Ze[Ee]),M=te,E=ye,A=ve,m=Ee),(Ue.equals(T)===!1||Se!==O)&&(i.blendColor(Ue.r,Ue.g,Ue.b,Se),T.copy(Ue),O=Se),v=I,D=!1}function Rt(I,Q){I.side===nr?ke(i.CULL_FACE):Me(i.CULL_FACE);let te=I.side===ci;Q&&(te=!te),It(te),I.blending===la&&I.transparent===!1?At(uo):At(I.blending,I.blendEquation,I.blendSrc,I.blendDst,I.blendEquationAlpha,I.blendSrcAlpha,I.blendDstAlpha,I.blendColor,I.blendAlpha,I.premultipliedAlpha),o.setFunc(I.depthFunc),o.setTest(I.depthTest),o.setMask(I.depthWrite),s.setMask(I.colorWrite);const ye=I.stencilWrite;a.setTest(ye),ye&&(a.setMask(I.stencilWriteMask),a.setFunc(I.stencilFunc,I.stencilRef,I.stencilFuncMask),a.setOp(I.stencilFail,I.stencilZFail,I.stencilZPass)),ft(I.polygonOffset,I.polygonOffsetFactor,I.polygonOffsetUnits),I.alphaToCoverage===!0?Me(i.SAMPLE_ALPHA_TO_COVERAGE):ke(i.SAMPLE_ALPHA_TO_COVERAGE)}function It(I){F!==I&&(I?i.frontFace(i.CW):i.frontFace(i.CCW),F=I)}function bt(I){I!==Gy?(Me(i.CULL_FACE),I!==V&&(I===Xp?i.cullFace(i.BACK):I===Vy?i.cullFace(i.FRONT):i.cullFace(i.FRONT_AND_BACK))):ke(i.CULL_FACE),V=I}function rn(I){I!==J&&($&&i.lineWidth(I),J=I)}function ft(I,Q,te){I?(Me(i.POLYGON_OFFSET_FILL),(k!==Q||q!==te)&&(k=Q,q=te,o.getReversed()&&(Q=-Q,te=-te),i.polygonOffset(Q,te))):ke(i.POLYGON_OFFSET_FILL)}function Xt(I){I?Me(i.SCISSOR_TEST):ke(i.SCISSOR_TEST)}function Bt(I){I===void 0&&(I=i.TEXTURE0+re-1),Z!==I&&(i.activeTexture(I),Z=I)}function qt(I,Q,te){te===void 0&&(Z===null?te=i.TEXTURE0+re-1:te=Z);let ye=ie[te];ye===void 0&&(ye={type:void 0,texture:void 0},ie[te]=ye),(ye.type!==I||ye.texture!==Q)&&(Z!==te&&(i.activeTexture(te),Z=te),i.bindTexture(I,Q||me[I]),ye.type=I,ye.texture=Q)}function W(){const I=ie[Z];I!==void 0&&I.type!==void 0&&(i.bindTexture(I.type,null),I.type=void 0,I.texture=void 0)}function Ae(){try{i.compressedTexImage2D(...arguments)}catch(I){wt("WebGLState:",I)}}function Ke(){try{i.compressedTexImage3D(...arguments)}catch(I){wt("WebGLState:",I)}}function je(){try{i.texSubImage2D(...arguments)}catch(I){wt("WebGLState:",I)}}function we(){try{i.texSubImage3D(...arguments)}catch(I){wt("WebGLState:",I)}}function St(){try{i.compressedTexSubImage2D(...arguments)}catch(I){wt("WebGLState:",I)}}function Ne(){try{i.compressedTexSubImage3D(...arguments)}catch(I){wt("WebGLState:",I)}}function Ye(){try{i.texStorage2D(...arguments)}catch(I){wt("WebGLState:",I)}}function u(){try{i.texStorage3D(...arguments)}catch(I){wt("WebGLState:",I)}}function y(){try{i.texImage2D(...arguments)}catch(I){wt("WebGLState:",I)}}function x(){try{i.texImage3D(...arguments)}catch(I){wt("WebGLState:",I)}}function N(I){return d[I]!==void 0?d[I]:i.getParameter(I)}function U(I,Q){d[I]!==Q&&(i.pixelStorei(I,Q),d[I]=Q)}function z(I){ae.equals(I)===!1&&(i.scissor(I.x,I.y,I.z,I.w),ae.copy(I))}function K(I){_e.equals(I)===!1&&(i.viewport(I.x,I.y,I.z,I.w),_e.copy(I))}function G(I,Q){let te=l.get(Q);te===void 0&&(te=new WeakMap,l.set(Q,te));let ye=te.get(I);ye===void 0&&(ye=i.getUniformBlockIndex(Q,I.name),i.uniformBlockBinding(Q,ye,ye),te.set(I,ye))}function Y(I,Q,te){const pe=l.get(Q).get(I);c[pe]!==te&&(i.bindBufferBase(i.UNIFORM_BUFFER,pe,te),c[pe]=te)}function oe(){i.disable(i.BLEND),i.disable(i.CULL_FACE),i.disable(i.DEPTH_TEST),i.disable(i.POLYGON_OFFSET_FILL),i.disable(i.SCISSOR_TEST),i.disable(i.STENCIL_TEST),i.disable(i.SAMPLE_ALPHA_TO_COVERAGE),i.blendEquation(i.FUNC_ADD),i.blendFunc(i.ONE,i.ZERO),i.blendFuncSeparate(i.ONE,i.ZERO,i.ONE,i.ZERO),i.blendColor(0,0,0,0),i.colorMask(!0,!0,!0,!0),i.clearColor(0,0,0,0),i.depthMask(!0),i.depthFunc(i.LESS),o.setReversed(!1),i.clearDepth(1),i.stencilMask(4294967295),i.stencilFunc(i.ALWAYS,0,4294967295),i.stencilOp(i.KEEP,i.KEEP,i.KEEP),i.clearStencil(0),i.cullFace(i.BACK),i.frontFace(i.CCW),i.polygonOffset(0,0),i.activeTexture(i.TEXTURE0),i.bindFramebuffer(i.FRAMEBUFFER,null),i.bindFramebuffer(i.DRAW_FRAMEBUFFER,null),i.bindFramebuffer(i.READ_FRAMEBUFFER,null),i.useProgram(null),i.lineWidth(1),i.scissor(0,0,i.canvas.width,i.canvas.height),i.viewport(0,0,i.canvas.width,i.canvas.height),i.pixelStorei(i.PACK_ALIGNMENT,4),i.pixelStorei(i.UNPACK_ALIGNMENT,4),i.pixelStorei(i.UNPACK_FLIP_Y_WEBGL,!1),i.pixelStorei(i.UNPACK_PREMULTIPLY_ALPHA_WEBGL,!1),i.pixelStorei(i.UNPACK_COLORSPACE_CONVERSION_WEBGL,i.BROWSER_DEFAULT_WEBGL),i.pixelStorei(i.PACK_ROW_LENGTH,0),i.pixelStorei(i.PACK_SKIP_PIXELS,0),i.pixelStorei(i.PACK_SKIP_ROWS,0),i.pixelStorei(i.UNPACK_ROW_LENGTH,0),i.pixelStorei(i.UNPACK_IMAGE_HEIGHT,0),i.pixelStorei(i.UNPACK_SKIP_PIXELS,0),i.pixelStorei(i.UNPACK_SKIP_ROWS,0),i.pixelStorei(i.UNPACK_SKIP_IMAGES,0),h={},d={},Z=null,ie={},f={},c={},p=new WeakMap,_=[],b=null,g=!1,v=null,S=null,M=null,E=null,C=null,A=null,m=null,T=new ht(0,0,0),O=0,D=!1,F=null,V=null,J=null,k=null,q=null,ae.set(0,0,i.canvas.width,i.canvas.height),_e.set(0,0,i.canvas.width,i.canvas.height),s.reset(),o.reset(),a.reset()}return{buffers:{color:s,depth:o,stencil:a},enable:Me,disable:ke,bindFramebuffer:et,drawBuffers:Fe,useProgram:rt,setBlending:At,setMaterial:Rt,setFlipSided:It,setCullFace:bt,setLineWidth:rn,setPolygonOffset:ft,setScissorTest:Xt,activeTexture:Bt,bindTexture:qt,unbindTexture:W,compressedTexImage2D:Ae,compressedTexImage3D:Ke,texImage2D:y,texImage3D:x,pixelStorei:U,getParameter:N,updateUBOMapping:G,uniformBlockBinding:Y,texStorage2D:Ye,texStorage3D:u,texSubImage2D:je,texSubImage3D:we,compressedTexSubImage2D:St,compressedTexSubImage3D:Ne,scissor:z,viewport:K,reset:oe}}function cT(i,e,t,n,r,s,o){const a=e.has("WEBGL_multisampled_render_to_texture")?e.get("WEBGL_multisampled_render_to_texture"):null,c=typeof navigator>"u"?!1:/OculusBrowser/g.test(navigator.userAgent),l=new nt,h=new WeakMap,d=new Set;let f;const p=new WeakMap,_=new Set,b=new FinalizationRegistry(u=>_.delete(u));let g=!1;try{g=typeof OffscreenCanvas<"u"&&new OffscreenCanvas(1,1).getContext("2d")!==null}catch{}function v(u,y){return g?new OffscreenCanvas(u,y):Jl("canvas")}function S(u,y,x){let N=1;const U=Ye(u);if((U.width>x||U.height>x)&&(N=x/Math.max(U.width,U.height)),N<1)if(typeof HTMLImageElement<"u"&&u instanceof HTMLImageElement||typeof HTMLCanvasElement<"u"&&u instanceof HTMLCanvasElement||typeof ImageBitmap<"u"&&u instanceof ImageBitmap||typeof VideoFrame<"u"&&u instanceof VideoFrame){const z=Math.floor(N*U.width),K=Math.floor(N*U.height);f===void 0&&(f=v(z,K));const G=y?v(z,K):f;return G.width=z,G.height=K,G.getContext("2d").drawImage(u,0,0,z,K),Qe("WebGLRenderer: Texture has been resized from ("+U.width+"x"+U.height+") to ("+z+"x"+K+")."),G}else return"data"in u&&Qe("WebGLRenderer: Image in DataTexture is too big ("+U.width+"x"+U.height+")."),u;return u}function M(u){return u.generateMipmaps}function E(u){i.generateMipmap(u)}function C(u){return u.isWebGLCubeRenderTarget?i.TEXTURE_CUBE_MAP:u.isWebGL3DRenderTarget?i.TEXTURE_3D:u.isWebGLArrayRenderTarget||u.isCompressedArrayTexture?i.TEXTURE_2D_ARRAY:i.TEXTURE_2D}function A(u,y,x,N,U,z=!1){if(u!==null){if(i[u]!==void 0)return i[u];Qe("WebGLRenderer: Attempt to use non-existing WebGL internal format '"+u+"'")}let K;N&&(K=e.get("EXT_texture_norm16"),K||Qe("WebGLRenderer: Unable to use normalized textures without EXT_texture_norm16 extension"));let G=y;if(y===i.RED&&(x===i.FLOAT&&(G=i.R32F),x===i.HALF_FLOAT&&(G=i.R16F),x===i.UNSIGNED_BYTE&&(G=i.R8),x===i.UNSIGNED_SHORT&&K&&(G=K.R16_EXT),x===i.SHORT&&K&&(G=K.R16_SNORM_EXT)),y===i.RED_INTEGER&&(x===i.UNSIGNED_BYTE&&(G=i.R8UI),x===i.UNSIGNED_SHORT&&(G=i.R16UI),x===i.UNSIGNED_INT&&(G=i.R32UI),x===i.BYTE&&(G=i.R8I),x===i.SHORT&&(G=i.R16I),x===i.INT&&(G=i.R32I)),y===i.RG&&(x===i.FLOAT&&(G=i.RG32F),x===i.HALF_FLOAT&&(G=i.RG16F),x===i.UNSIGNED_BYTE&&(G=i.RG8),x===i.UNSIGNED_SHORT&&K&&(G=K.RG16_EXT),x===i.SHORT&&K&&(G=K.RG16_SNORM_EXT)),y===i.RG_INTEGER&&(x===i.UNSIGNED_BYTE&&(G=i.RG8UI),x===i.UNSIGNED_SHORT&&(G=i.RG16UI),x===i.UNSIGNED_INT&&(G=i.RG32UI),x===i.BYTE&&(G=i.RG8I),x===i.SHORT&&(G=i.RG16I),x===i.INT&&(G=i.RG32I)),y===i.RGB_INTEGER&&(x===i.UNSIGNED_BYTE&&(G=i.RGB8UI),x===i.UNSIGNED_SHORT&&(G=i.RGB16UI),x===i.UNSIGNED_INT&&(G=i.RGB32UI),x===i.BYTE&&(G=i.RGB8I),x===i.SHORT&&(G=i.RGB16I),x===i.INT&&(G=i.RGB32I)),y===i.RGBA_INTEGER&&(x===i.UNSIGNED_BYTE&&(G=i.RGBA8UI),x===i.UNSIGNED_SHORT&&(G=i.RGBA16UI),x===i.UNSIGNED_INT&&(G=i.RGBA32UI),x===i.BYTE&&(G=i.RGBA8I),x===i.SHORT&&(G=i.RGBA16I),x===i.INT&&(G=i.RGBA32I)),y===i.RGB&&(x===i.UNSIGNED_SHORT&&K&&(G=K.RGB16_EXT),x===i.SHORT&&K&&(G=K.RGB16_SNORM_EXT),x===i.UNSIGNED_INT_5_9_9_9_REV&&(G=i.RGB9_E5),x===i.UNSIGNED_INT_10F_11F_11F_REV&&(G=i.R11F_G11F_B10F)),y===i.RGBA){const Y=z?jl:xt.getTransfer(U);x===i.FLOAT&&(G=i.RGBA32F),x===i.HALF_FLOAT&&(G=i.RGBA16F),x===i.UNSIGNED_BYTE&&(G=Y===Ot?i.SRGB8_ALPHA8:i.RGBA8),x===i.UNSIGNED_SHORT&&K&&(G=K.RGBA16_EXT),x===i.SHORT&&K&&(G=K.RGBA16_SNORM_EXT),x===i.UNSIGNED_SHORT_4_4_4_4&&(G=i.RGBA4),x===i.UNSIGNED_SHORT_5_5_5_1&&(G=i.RGB5_A1)}return(G===i.R16F||G===i.R32F||G===i.RG16F||G===i.RG32F||G===i.RGBA16F||G===i.RGBA32F)&&e.get("EXT_color_buffer_float"),G}function m(u,y){let x;return u?y===null||y===ar||y===xo?x=i.DEPTH24_STENCIL8:y===zi?x=i.DEPTH32F_STENCIL8:y===ma&&(x=i.DEPTH24_STENCIL8,Qe("DepthTexture: 16 bit depth attachment is not supported with stencil. Using 24-bit attachment.")):y===null||y===ar||y===xo?x=i.DEPTH_COMPONENT24:y===zi?x=i.DEPTH_COMPONENT32F:y===ma&&(x=i.DEPTH_COMPONENT16),x}function T(u,y){return M(u)===!0||u.isFramebufferTexture&&u.minFilter!==Hn&&u.minFilter!==li?Math.log2(Math.max(y.width,y.height))+1:u.mipmaps.length>0?u.mipmaps.length:u.isCompressedTexture&&Array.isArray(u.image)?y.mipmaps.length:1}function O(u){const y=new WeakRef(u);n.get(u).__ref=y,_.add(y),b.register(u,y,y)}function D(u){const y=n.get(u).__ref;y!==void 0&&(_.delete(y),b.unregister(y))}function F(u){J(u.target)}function V(u){k(u.target)}function J(u){u.removeEventListener("dispose",F),D(u),re(u),u.isVideoTexture&&h.delete(u),u.isHTMLTexture&&d.delete(u)}function k(u){u.removeEventListener("dispose",V),D(u),se(u)}function q(){for(const u of _){const y=u.deref();y!==void 0&&(y.isRenderTarget===!0?k(y):J(y))}_.clear(),d.clear()}function re(u){const y=n.get(u);if(y.__webglInit===void 0)return;const x=u.source,N=p.get(x);if(N){const U=N[y.__cacheKey];U.usedTimes--,U.usedTimes===0&&$(u),Object.keys(N).length===0&&p.delete(x)}n.remove(u)}function $(u){const y=n.get(u);i.deleteTexture(y.__webglTexture);const x=u.source,N=p.get(x);delete N[y.__cacheKey],o.memory.textures--}function se(u){const y=n.get(u);y.__depthDisposeCallback&&y.__depthDisposeCallback();const x=u.depthTexture;if(x&&x.renderTarget===u&&J(x),u.isWebGLCubeRenderTarget)for(let U=0;U<6;U++){if(Array.isArray(y.__webglFramebuffer[U]))for(let z=0;z<y.__webglFramebuffer[U].length;z++)i.deleteFramebuffer(y.__webglFramebuffer[U][z]);else i.deleteFramebuffer(y.__webglFramebuffer[U]);y.__webglDepthbuffer&&i.deleteRenderbuffer(y.__webglDepthbuffer[U])}else{if(Array.isArray(y.__webglFramebuffer))for(let U=0;U<y.__webglFramebuffer.length;U++)i.deleteFramebuffer(y.__webglFramebuffer[U]);else i.deleteFramebuffer(y.__webglFramebuffer);if(y.__webglDepthbuffer&&i.deleteRenderbuffer(y.__webglDepthbuffer),y.__webglMultisampledFramebuffer&&i.deleteFramebuffer(y.__webglMultisampledFramebuffer),y.__webglColorRenderbuffer)for(let U=0;U<y.__webglColorRenderbuffer.length;U++)y.__webglColorRenderbuffer[U]&&i.deleteRenderbuffer(y.__webglColorRenderbuffer[U]);y.__webglDepthRenderbuffer&&i.deleteRenderbuffer(y.__webglDepthRenderbuffer)}const N=u.textures;for(let U=0,z=N.length;U<z;U++){const K=n.get(N[U]);K.__webglTexture&&(i.deleteTexture(K.__webglTexture),o.memory.textures--),n.remove(N[U])}n.remove(u)}let ne=0;function Z(){ne=0}function ie(){return ne}function de(u){ne=u}function he(){const u=ne;return u>=r.maxTextures&&Qe("WebGLTextures: Trying to use "+(u+1)+" texture units while this GPU supports only "+r.maxTextures),ne+=1,u}function ae(u){const y=[];return y.push(u.wrapS),y.push(u.wrapT),y.push(u.wrapR||0),y.push(u.magFilter),y.push(u.minFilter),y.push(u.anisotropy),y.push(u.internalFormat),y.push(u.format),y.push(u.type),y.push(u.generateMipmaps),y.push(u.mipmapsAutoUpdate),y.push(u.premultiplyAlpha),y.push(u.flipY),y.push(u.unpackAlignment),y.push(u.colorSpace),y.join()}function _e(u,y){const x=n.get(u);if(u.isVideoTexture&&St(u),u.isRenderTargetTexture===!1&&u.isExternalTexture!==!0&&u.version>0&&x.__version!==u.version){const N=u.image;if(N===null)Qe("WebGLRenderer: Texture marked for update but no image data found.");else if(N.complete===!1)Qe("WebGLRenderer: Texture marked for update but image is incomplete");else{Rt(x,u,y);return}}else u.isExternalTexture&&(x.__webglTexture=u.sourceTexture?u.sourceTexture:null);t.bindTexture(i.TEXTURE_2D,x.__webglTexture,i.TEXTURE0+y)}function xe(u,y){const x=n.get(u);if(u.isRenderTargetTexture===!1&&u.version>0&&x.__version!==u.version){Rt(x,u,y);return}else u.isExternalTexture&&(x.__webglTexture=u.sourceTexture?u.sourceTexture:null);t.bindTexture(i.TEXTURE_2D_ARRAY,x.__webglTexture,i.TEXTURE0+y)}function me(u,y){const x=n.get(u);if(u.isRenderTargetTexture===!1&&u.version>0&&x.__version!==u.version){Rt(x,u,y);return}t.bindTexture(i.TEXTURE_3D,x.__webglTexture,i.TEXTURE0+y)}function Me(u,y){const x=n.get(u);if(u.version>0&&x.__version!==u.version){It(x,u,y);return}t.bindTexture(i.TEXTURE_CUBE_MAP,x.__webglTexture,i.TEXTURE0+y)}const ke={[Ah]:i.REPEAT,[Mr]:i.CLAMP_TO_EDGE,[Rh]:i.MIRRORED_REPEAT},et={[Hn]:i.NEAREST,[hS]:i.NEAREST_MIPMAP_NEAREST,[ka]:i.NEAREST_MIPMAP_LINEAR,[li]:i.LINEAR,[gu]:i.LINEAR_MIPMAP_NEAREST,[Yr]:i.LINEAR_MIPMAP_LINEAR},Fe={[mS]:i.NEVER,[r0]:i.ALWAYS,[gS]:i.LESS,[n0]:i.LEQUAL,[_S]:i.EQUAL,[i0]:i.GEQUAL,[vS]:i.GREATER,[xS]:i.NOTEQUAL};function rt(u,y){if(y.type===zi&&e.has("OES_texture_float_linear")===!1&&(y.magFilter===li||y.magFilter===gu||y.magFilter===ka||y.magFilter===Yr||y.minFilter===li||y.minFilter===gu||y.minFilter===ka||y.minFilter===Yr)&&Qe("WebGLRenderer: Unable to use linear filtering with floating point textures. OES_texture_float_linear not supported on this device."),i.texParameteri(u,i.TEXTURE_WRAP_S,ke[y.wrapS]),i.texParameteri(u,i.TEXTURE_WRAP_T,ke[y.wrapT]),(u===i.TEXTURE_3D||u===i.TEXTURE_2D_ARRAY)&&i.texParameteri(u,i.TEXTURE_WRAP_R,ke[y.wrapR]),i.texParameteri(u,i.TEXTURE_MAG_FILTER,et[y.magFilter]),i.texParameteri(u,i.TEXTURE_MIN_FILTER,et[y.minFilter]),y.compareFunction&&(i.texParameteri(u,i.TEXTURE_COMPARE_MODE,i.COMPARE_REF_TO_TEXTURE),i.texParameteri(u,i.TEXTURE_COMPARE_FUNC,Fe[y.compareFunction])),e.has("EXT_texture_filter_anisotropic")===!0){if(y.magFilter===Hn||y.minFilter!==ka&&y.minFilter!==Yr||y.type===zi&&e.has("OES_texture_float_linear")===!1)return;if(y.anisotropy>1||n.get(y).__currentAnisotropy){const x=e.get("EXT_texture_filter_anisotropic");i.texParameterf(u,x.TEXTURE_MAX_ANISOTROPY_EXT,Math.min(y.anisotropy,r.getMaxAnisotropy())),n.get(y).__currentAnisotropy=y.anisotropy}}}function Xe(u,y){let x=!1;u.__webglInit===void 0&&(u.__webglInit=!0,y.addEventListener("dispose",F),O(y));const N=y.source;let U=p.get(N);U===void 0&&(U={},p.set(N,U));const z=ae(y);if(z!==u.__cacheKey){U[z]===void 0&&(U[z]={texture:i.createTexture(),usedTimes:0},o.memory.textures++,x=!0),U[z].usedTimes++;const K=U[u.__cacheKey];K!==void 0&&(U[u.__cacheKey].usedTimes--,K.usedTimes===0&&$(y)),u.__cacheKey=z,u.__webglTexture=U[z].texture}return x}function Ze(u,y,x){return Math.floor(Math.floor(u/x)/y)}function At(u,y,x,N){const z=u.updateRanges;if(z.length===0)t.texSubImage2D(i.TEXTURE_2D,0,0,0,y.width,y.height,x,N,y.data);else{z.sort((I,Q)=>I.start-Q.start);let K=0;for(let I=1;I<z.length;I++){const Q=z[K],te=z[I],ye=Q.start+Q.count,pe=Ze(te.start,y.width,4),ve=Ze(Q.start,y.width,4);te.start<=ye+1&&pe===ve&&Ze(te.start+te.count-1,y.width,4)===pe?Q.count=Math.max(Q.count,te.start+te.count-Q.start):(++K,z[K]=te)}z.length=K+1;const G=t.getParameter(i.UNPACK_ROW_LENGTH),Y=t.getParameter(i.UNPACK_SKIP_PIXELS),oe=t.getParameter(i.UNPACK_SKIP_ROWS);t.pixelStorei(i.UNPACK_ROW_LENGTH,y.width);for(let I=0,Q=z.length;I<Q;I++){const te=z[I],ye=Math.floor(te.start/4),pe=Math.ceil(te.count/4),ve=ye%y.width,Ee=Math.floor(ye/y.width),Ue=pe,Se=1;t.pixelStorei(i.UNPACK_SKIP_PIXELS,ve),t.pixelStorei(i.UNPACK_SKIP_ROWS,Ee),t.texSubImage2D(i.TEXTURE_2D,0,ve,Ee,Ue,Se,x,N,y.data)}u.clearUpdateRanges(),t.pixelStorei(i.UNPACK_ROW_LENGTH,G),t.pixelStorei(i.UNPACK_SKIP_PIXELS,Y),t.pixelStorei(i.UNPACK_SKIP_ROWS,oe)}}function Rt(u,y,x){let N=i.TEXTURE_2D;(y.isDataArrayTexture||y.isCompressedArrayTexture)&&(N=i.TEXTURE_2D_ARRAY),y.isData3DTexture&&(N=i.TEXTURE_3D);const U=Xe(u,y),z=y.source;t.bindTexture(N,u.__webglTexture,i.TEXTURE0+x);const K=n.get(z);if(z.version!==K.__version||U===!0){if(t.activeTexture(i.TEXTURE0+x),(typeof ImageBitmap<"u"&&y.image instanceof ImageBitmap)===!1){const Se=xt.getPrimaries(xt.workingColorSpace),Ve=y.colorSpace===qr?null:xt.getPrimaries(y.colorSpace),tt=y.colorSpace===qr||Se===Ve?i.NONE:i.BROWSER_DEFAULT_WEBGL;t.pixelStorei(i.UNPACK_FLIP_Y_WEBGL,y.flipY),t.pixelStorei(i.UNPACK_PREMULTIPLY_ALPHA_WEBGL,y.premultiplyAlpha),t.pixelStorei(i.UNPACK_COLORSPACE_CONVERSION_WEBGL,tt)}t.pixelStorei(i.UNPACK_ALIGNMENT,y.unpackAlignment);let Y=S(y.image,!1,r.maxTextureSize);Y=Ne(y,Y);const oe=s.convert(y.format,y.colorSpace),I=s.convert(y.type);let Q=A(y.internalFormat,oe,I,y.normalized,y.colorSpace,y.isVideoTexture);rt(N,y);let te;const ye=y.mipmaps,pe=y.isVideoTexture!==!0,ve=K.__version===void 0||U===!0,Ee=z.dataReady,Ue=T(y,Y);if(y.isDepthTexture)Q=m(y.format===$r,y.type),ve&&(pe?t.texStorage2D(i.TEXTURE_2D,1,Q,Y.width,Y.height):t.texImage2D(i.TEXTURE_2D,0,Q,Y.width,Y.height,0,oe,I,null));else if(y.isDataTexture)if(ye.length>0){pe&&ve&&t.texStorage2D(i.TEXTURE_2D,Ue,Q,ye[0].width,ye[0].height);for(let Se=0,Ve=ye.length;Se<Ve;Se++)te=ye[Se],pe?Ee&&t.texSubImage2D(i.TEXTURE_2D,Se,0,0,te.width,te.height,oe,I,te.data):t.texImage2D(i.TEXTURE_2D,Se,Q,te.width,te.height,0,oe,I,te.data);y.generateMipmaps=!1}else pe?(ve&&t.texStorage2D(i.TEXTURE_2D,Ue,Q,Y.width,Y.height),Ee&&At(y,Y,oe,I)):t.texImage2D(i.TEXTURE_2D,0,Q,Y.width,Y.height,0,oe,I,Y.data);else if(y.isCompressedTexture)if(y.isCompressedArrayTexture){pe&&ve&&t.texStorage3D(i.TEXTURE_2D_ARRAY,Ue,Q,ye[0].width,ye[0].height,Y.depth);for(let Se=0,Ve=ye.length;Se<Ve;Se++)if(te=ye[Se],y.format!==rr)if(oe!==null)if(pe){if(Ee)if(y.layerUpdates.size>0){const tt=Nm(te.width,te.height,y.format,y.type);for(const Pe of y.layerUpdates){const lt=te.data.subarray(Pe*tt/te.data.BYTES_PER_ELEMENT,(Pe+1)*tt/te.data.BYTES_PER_ELEMENT);t.compressedTexSubImage3D(i.TEXTURE_2D_ARRAY,Se,0,0,Pe,te.width,te.height,1,oe,lt)}}else t.compressedTexSubImage3D(i.TEXTURE_2D_ARRAY,Se,0,0,0,te.width,te.height,Y.depth,oe,te.data)}else t.compressedTexImage3D(i.TEXTURE_2D_ARRAY,Se,Q,te.width,te.height,Y.depth,0,te.data,0,0);else Qe("WebGLRenderer: Attempt to load unsupported compressed texture format in .uploadTexture()");else pe?Ee&&t.texSubImage3D(i.TEXTURE_2D_ARRAY,Se,0,0,0,te.width,te.height,Y.depth,oe,I,te.data):t.texImage3D(i.TEXTURE_2D_ARRAY,Se,Q,te.width,te.height,Y.depth,0,oe,I,te.data);y.layerUpdates.size>0&&y.clearLayerUpdates()}else{pe&&ve&&t.texStorage2D(i.TEXTURE_2D,Ue,Q,ye[0].width,ye[0].height);for(let Se=0,Ve=ye.length;Se<Ve;Se++)te=ye[Se],y.format!==rr?oe!==null?pe?Ee&&t.compressedTexSubImage2D(i.TEXTURE_2D,Se,0,0,te.width,te.height,oe,te.data):t.compressedTexImage2D(i.TEXTURE_2D,Se,Q,te.width,te.height,0,te.data):Qe("WebGLRenderer: Attempt to load unsupported compressed texture format in .uploadTexture()"):pe?Ee&&t.texSubImage2D(i.TEXTURE_2D,Se,0,0,te.width,te.height,oe,I,te.data):t.texImage2D(i.TEXTURE_2D,Se,Q,te.width,te.height,0,oe,I,te.data)}else if(y.isDataArrayTexture)if(pe){if(ve&&t.texStorage3D(i.TEXTURE_2D_ARRAY,Ue,Q,Y.width,Y.height,Y.depth),Ee)if(y.layerUpdates.size>0){const Se=Nm(Y.width,Y.height,y.format,y.type);for(const Ve of y.layerUpdates){const tt=Y.data.subarray(Ve*Se/Y.data.BYTES_PER_ELEMENT,(Ve+1)*Se/Y.data.BYTES_PER_ELEMENT);t.texSubImage3D(i.TEXTURE_2D_ARRAY,0,0,0,Ve,Y.width,Y.height,1,oe,I,tt)}y.clearLayerUpdates()}else t.texSubImage3D(i.TEXTURE_2D_ARRAY,0,0,0,0,Y.width,Y.height,Y.depth,oe,I,Y.data)}else t.texImage3D(i.TEXTURE_2D_ARRAY,0,Q,Y.width,Y.height,Y.depth,0,oe,I,Y.data);else if(y.isData3DTexture)pe?(ve&&t.texStorage3D(i.TEXTURE_3D,Ue,Q,Y.width,Y.height,Y.depth),Ee&&t.texSubImage3D(i.TEXTURE_3D,0,0,0,0,Y.width,Y.height,Y.depth,oe,I,Y.data)):t.texImage3D(i.TEXTURE_3D,0,Q,Y.width,Y.height,Y.depth,0,oe,I,Y.data);else if(y.isFramebufferTexture){if(ve)if(pe)t.texStorage2D(i.TEXTURE_2D,Ue,Q,Y.width,Y.height);else{let Se=Y.width,Ve=Y.height;for(let tt=0;tt<Ue;tt++)t.texImage2D(i.TEXTURE_2D,tt,Q,Se,Ve,0,oe,I,null),Se>>=1,Ve>>=1}}else if(y.isHTMLTexture){if("texElementImage2D"in i){const Se=i.canvas;if(Se.hasAttribute("layoutsubtree")||Se.setAttribute("layoutsubtree","true"),Y.parentNode!==Se){Se.appendChild(Y),d.add(y),Se.onpaint=Ve=>{const tt=Ve.changedElements;for(const Pe of d)tt.includes(Pe.image)&&(Pe.needsUpdate=!0)},Se.requestPaint();return}if(i.texElementImage2D.length===3)i.texElementImage2D(i.TEXTURE_2D,i.RGBA8,Y);else{const tt=i.RGBA,Pe=i.RGBA,lt=i.UNSIGNED_BYTE;i.texElementImage2D(i.TEXTURE_2D,0,tt,Pe,lt,Y)}i.texParameteri(i.TEXTURE_2D,i.TEXTURE_MIN_FILTER,i.LINEAR),i.texParameteri(i.TEXTURE_2D,i.TEXTURE_WRAP_S,i.CLAMP_TO_EDGE),i.texParameteri(i.TEXTURE_2D,i.TEXTURE_WRAP_T,i.CLAMP_TO_EDGE)}}else if(ye.length>0){if(pe&&ve){const Se=Ye(ye[0]);t.texStorage2D(i.TEXTURE_2D,Ue,Q,Se.width,Se.height)}for(let Se=0,Ve=ye.length;Se<Ve;Se++)te=ye[Se],pe?Ee&&t.texSubImage2D(i.TEXTURE_2D,Se,0,0,oe,I,te):t.texImage2D(i.TEXTURE_2D,Se,Q,oe,I,te);y.generateMipmaps=!1}else if(pe){if(ve){const Se=Ye(Y);t.texStorage2D(i.TEXTURE_2D,Ue,Q,Se.width,Se.height)}Ee&&t.texSubImage2D(i.TEXTURE_2D,0,0,0,oe,I,Y)}else t.texImage2D(i.TEXTURE_2D,0,Q,oe,I,Y);M(y)&&y.mipmapsAutoUpdate===!0&&E(N),K.__version=z.version,y.onUpdate&&y.onUpdate(y)}u.__version=y.version}function It(u,y,x){if(y.image.length!==6)return;const N=Xe(u,y),U=y.source;t.bindTexture(i.TEXTURE_CUBE_MAP,u.__webglTexture,i.TEXTURE0+x);const z=n.get(U);if(U.version!==z.__version||N===!0){t.activeTexture(i.TEXTURE0+x);const K=xt.getPrimaries(xt.workingColorSpace),G=y.colorSpace===qr?null:xt.getPrimaries(y.colorSpace),Y=y.colorSpace===qr||K===G?i.NONE:i.BROWSER_DEFAULT_WEBGL;t.pixelStorei(i.UNPACK_FLIP_Y_WEBGL,y.flipY),t.pixelStorei(i.UNPACK_PREMULTIPLY_ALPHA_WEBGL,y.premultiplyAlpha),t.pixelStorei(i.UNPACK_ALIGNMENT,y.unpackAlignment),t.pixelStorei(i.UNPACK_COLORSPACE_CONVERSION_WEBGL,Y);const oe=y.isCompressedTexture||y.image[0].isCompressedTexture,I=y.image[0]&&y.image[0].isDataTexture,Q=[];for(let Pe=0;Pe<6;Pe++)!oe&&!I?Q[Pe]=S(y.image[Pe],!0,r.maxCubemapSize):Q[Pe]=I?y.image[Pe].image:y.image[Pe],Q[Pe]=Ne(y,Q[Pe]);const te=Q[0],ye=s.convert(y.format,y.colorSpace),pe=s.convert(y.type);let ve=A(y.internalFormat,ye,pe,y.normalized,y.colorSpace);const Ee=y.isVideoTexture!==!0,Ue=z.__version===void 0||N===!0,Se=U.dataReady;let Ve=T(y,te);rt(i.TEXTURE_CUBE_MAP,y);let tt;if(y.isDepthTexture){if(ve=m(y.format===$r,y.type),Ue)if(Ee)t.texStorage2D(i.TEXTURE_CUBE_MAP,1,ve,te.width,te.height);else for(let Pe=0;Pe<6;Pe++)t.texImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,0,ve,te.width,te.height,0,ye,pe,null)}else if(oe){Ee&&Ue&&t.texStorage2D(i.TEXTURE_CUBE_MAP,Ve,ve,te.width,te.height);for(let Pe=0;Pe<6;Pe++){tt=Q[Pe].mipmaps;for(let lt=0;lt<tt.length;lt++){const Yt=tt[lt];y.format!==rr?ye!==null?Ee?Se&&t.compressedTexSubImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt,0,0,Yt.width,Yt.height,ye,Yt.data):t.compressedTexImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt,ve,Yt.width,Yt.height,0,Yt.data):Qe("WebGLRenderer: Attempt to load unsupported compressed texture format in .setTextureCube()"):Ee?Se&&t.texSubImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt,0,0,Yt.width,Yt.height,ye,pe,Yt.data):t.texImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt,ve,Yt.width,Yt.height,0,ye,pe,Yt.data)}}}else{if(tt=y.mipmaps,Ee&&Ue){tt.length>0&&Ve++;const Pe=Ye(Q[0]);t.texStorage2D(i.TEXTURE_CUBE_MAP,Ve,ve,Pe.width,Pe.height)}for(let Pe=0;Pe<6;Pe++)if(I){Ee?Se&&t.texSubImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,0,0,0,Q[Pe].width,Q[Pe].height,ye,pe,Q[Pe].data):t.texImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,0,ve,Q[Pe].width,Q[Pe].height,0,ye,pe,Q[Pe].data);for(let lt=0;lt<tt.length;lt++){const $n=tt[lt].image[Pe].image;Ee?Se&&t.texSubImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt+1,0,0,$n.width,$n.height,ye,pe,$n.data):t.texImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt+1,ve,$n.width,$n.height,0,ye,pe,$n.data)}}else{Ee?Se&&t.texSubImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,0,0,0,ye,pe,Q[Pe]):t.texImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,0,ve,ye,pe,Q[Pe]);for(let lt=0;lt<tt.length;lt++){const Yt=tt[lt];Ee?Se&&t.texSubImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt+1,0,0,ye,pe,Yt.image[Pe]):t.texImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt+1,ve,ye,pe,Yt.image[Pe])}}}M(y)&&y.mipmapsAutoUpdate===!0&&E(i.TEXTURE_CUBE_MAP),z.__version=U.version,y.onUpdate&&y.onUpdate(y)}u.__version=y.version}function bt(u,y,x,N,U,z){const K=s.convert(x.format,x.colorSpace),G=s.convert(x.type),Y=A(x.internalFormat,K,G,x.normalized,x.colorSpace),oe=n.get(y),I=n.get(x);if(I.__renderTarget=y,!oe.__hasExternalTextures){const Q=Math.max(1,y.width>>z),te=Math.max(1,y.height>>z);U===i.TEXTURE_3D||U===i.TEXTURE_2D_ARRAY?t.texImage3D(U,z,Y,Q,te,y.depth,0,K,G,null):t.texImage2D(U,z,Y,Q,te,0,K,G,null)}t.bindFramebuffer(i.FRAMEBUFFER,u),we(y)?a.framebufferTexture2DMultisampleEXT(i.FRAMEBUFFER,N,U,I.__webglTexture,0,je(y)):(U===i.TEXTURE_2D||U>=i.TEXTURE_CUBE_MAP_POSITIVE_X&&U<=i.TEXTURE_CUBE_MAP_NEGATIVE_Z)&&i.framebufferTexture2D(i.FRAMEBUFFER,N,U,I.__webglTexture,z),t.bindFramebuffer(i.FRAMEBUFFER,null)}function rn(u,y,x){if(i.bindRenderbuffer(i.RENDERBUFFER,u),y.depthBuffer){const N=y.depthTexture,U=N&&N.isDepthTexture?N.type:null,z=m(y.stencilBuffer,U),K=y.stencilBuffer?i.DEPTH_STENCIL_ATTACHMENT:i.DEPTH_ATTACHMENT;we(y)?a.renderbufferStorageMultisampleEXT(i.RENDERBUFFER,je(y),z,y.width,y.height):x?i.renderbufferStorageMultisample(i.RENDERBUFFER,je(y),z,y.width,y.height):i.renderbufferStorage(i.RENDERBUFFER,z,y.width,y.height),i.framebufferRenderbuffer(i.FRAMEBUFFER,K,i.RENDERBUFFER,u)}else{const N=y.textures;for(let U=0;U<N.length;U++){const z=N[U],K=s.convert(z.format,z.colorSpace),G=s.convert(z.type),Y=A(z.internalFormat,K,G,z.normalized,z.colorSpace);we(y)?a.renderbufferStorageMultisampleEXT(i.RENDERBUFFER,je(y),Y,y.width,y.height):x?i.renderbufferStorageMultisample(i.RENDERBUFFER,je(y),Y,y.width,y.height):i.renderbufferStorage(i.RENDERBUFFER,Y,y.width,y.height)}}i.bindRenderbuffer(i.RENDERBUFFER,null)}function ft(u,y,x){const N=y.isWebGLCubeRenderTarget===!0;if(t.bindFramebuffer(i.FRAMEBUFFER,u),!(y.depthTexture&&y.depthTexture.isDepthTexture))throw new Error("THREE.WebGLTextures: renderTarget.depthTexture must be an instance of THREE.DepthTexture.");const U=n.get(y.depthTexture);U.__renderTarget=y;const z=N?y.depthTexture.image[0]:y.depthTexture.image;(!U.__webglTexture||z.width!==y.width||z.height!==y.height)&&(z.width=y.width,z.height=y.height,y.depthTexture.needsUpdate=!0),N?Me(y.depthTexture,0):_e(y.depthTexture,0);const K=U.__webglTexture,G=je(y),Y=N?i.TEXTURE_CUBE_MAP_POSITIVE_X+x:i.TEXTURE_2D,oe=y.depthTexture.format===$r?i.DEPTH_STENCIL_ATTACHMENT:i.DEPTH_ATTACHMENT;if(y.depthTexture.format===Jr)we(y)?a.framebufferTexture2DMultisampleEXT(i.FRAMEBUFFER,oe,Y,K,0,G):i.framebufferTexture2D(i.FRAMEBUFFER,oe,Y,K,0);else if(y.depthTexture.format===$r)we(y)?a.framebufferTexture2DMultisampleEXT(i.FRAMEBUFFER,oe,Y,K,0,G):i.framebufferTexture2D(i.FRAMEBUFFER,oe,Y,K,0);else throw new Error("THREE.WebGLTextures: Unknown depthTexture format.")}function Xt(u){const y=n.get(u),x=u.isWebGLCubeRenderTarget===!0;if(y.__boundDepthTexture!==u.depthTexture){const N=u.depthTexture;if(y.__depthDisposeCallback&&y.__depthDisposeCallback(),N){const U=()=>{delete y.__boundDepthTexture,delete y.__depthDisposeCallback,N.removeEventListener("dispose",U)};N.addEventListener("dispose",U),y.__depthDisposeCallback=U}y.__boundDepthTexture=N}if(u.depthTexture&&!y.__autoAllocateDepthBuffer)if(x)for(let N=0;N<6;N++)ft(y.__webglFramebuffer[N],u,N);else u.texture.mipmaps.length>0?ft(y.__webglFramebuffer[0],u,0):ft(y.__webglFramebuffer,u,0);else if(x){y.__webglDepthbuffer=[];for(let N=0;N<6;N++)if(t.bindFramebuffer(i.FRAMEBUFFER,y.__webglFramebuffer[N]),y.__webglDepthbuffer[N]===void 0)y.__webglDepthbuffer[N]=i.createRenderbuffer(),rn(y.__webglDepthbuffer[N],u,!1);else{const U=u.stencilBuffer?i.DEPTH_STENCIL_ATTACHMENT:i.DEPTH_ATTACHMENT,z=y.__webglDepthbuffer[N];i.bindRenderbuffer(i.RENDERBUFFER,z),i.framebufferRenderbuffer(i.FRAMEBUFFER,U,i.RENDERBUFFER,z)}}else if(u.texture.mipmaps.length>0?t.bindFramebuffer(i.FRAMEBUFFER,y.__webglFramebuffer[0]):t.bindFramebuffer(i.FRAMEBUFFER,y.__webglFramebuffer),y.__webglDepthbuffer===void 0)y.__webglDepthbuffer=i.createRenderbuffer(),rn(y.__webglDepthbuffer,u,!1);else{const U=u.stencilBuffer?i.DEPTH_STENCIL_ATTACHMENT:i.DEPTH_ATTACHMENT,z=y.__webglDepthbuffer;i.bindRenderbuffer(i.RENDERBUFFER,z),i.framebufferRenderbuffer(i.FRAMEBUFFER,U,i.RENDERBUFFER,z)}t.bindFramebuffer(i.FRAMEBUFFER,null)}function Bt(u,y,x){const N=n.get(u);y!==void 0&&bt(N.__webglFramebuffer,u,u.texture,i.COLOR_ATTACHMENT0,i.TEXTURE_2D,0),x!==void 0&&Xt(u)}function qt(u){const y=u.texture,x=n.get(u),N=n.get(y);u.addEventListener("dispose",V),O(u);const U=u.textures,z=u.isWebGLCubeRenderTarget===!0,K=U.length>1;if(K||(N.__webglTexture===void 0&&(N.__webglTexture=i.createTexture()),N.__version=y.version,o.memory.textures++),z){x.__webglFramebuffer=[];for(let G=0;G<6;G++)if(y.mipmaps.length>0){x.__webglFramebuffer[G]=[];for(let Y=0;Y<y.mipmaps.length;Y++)x.__webglFramebuffer[G][Y]=i.createFramebuffer()}else x.__webglFramebuffer[G]=i.createFramebuffer()}else{if(y.mipmaps.length>0){x.__webglFramebuffer=[];for(let G=0;G<y.mipmaps.length;G++)x.__webglFramebuffer[G]=i.createFramebuffer()}else x.__webglFramebuffer=i.createFramebuffer();if(K)for(let G=0,Y=U.length;G<Y;G++){const oe=n.get(U[G]);oe.__webglTexture===void 0&&(oe.__webglTexture=i.createTexture(),o.memory.textures++)}if(u.samples>0&&we(u)===!1){x.__webglMultisampledFramebuffer=i.createFramebuffer(),x.__webglColorRenderbuffer=[],t.bindFramebuffer(i.FRAMEBUFFER,x.__webglMultisampledFramebuffer);for(let G=0;G<U.length;G++){const Y=U[G];x.__webglColorRenderbuffer[G]=i.createRenderbuffer(),i.bindRenderbuffer(i.RENDERBUFFER,x.__webglColorRenderbuffer[G]);const oe=s.convert(Y.format,Y.colorSpace),I=s.convert(Y.type),Q=A(Y.internalFormat,oe,I,Y.normalized,Y.colorSpace,u.isXRRenderTarget===!0),te=je(u);i.renderbufferStorageMultisample(i.RENDERBUFFER,te,Q,u.width,u.height),i.framebufferRenderbuffer(i.FRAMEBUFFER,i.COLOR_ATTACHMENT0+G,i.RENDERBUFFER,x.__webglColorRenderbuffer[G])}i.bindRenderbuffer(i.RENDERBUFFER,null),u.depthBuffer&&(x.__webglDepthRenderbuffer=i.createRenderbuffer(),rn(x.__webglDepthRenderbuffer,u,!0)),t.bindFramebuffer(i.FRAMEBUFFER,null)}}if(z){t.bindTexture(i.TEXTURE_CUBE_MAP,N.__webglTexture),rt(i.TEXTURE_CUBE_MAP,y);for(let G=0;G<6;G++)if(y.mipmaps.length>0)for(let Y=0;Y<y.mipmaps.length;Y++)bt(x.__webglFramebuffer[G][Y],u,y,i.COLOR_ATTACHMENT0,i.TEXTURE_CUBE_MAP_POSITIVE_X+G,Y);else bt(x.__webglFramebuffer[G],u,y,i.COLOR_ATTACHMENT0,i.TEXTURE_CUBE_MAP_POSITIVE_X+G,0);M(y)?E(i.TEXTURE_CUBE_MAP):y.mipmaps.length>0&&i.texParameteri(i.TEXTURE_CUBE_MAP,i.TEXTURE_MAX_LEVEL,y.mipmaps.length-1),t.unbindTexture()}else if(K){for(let G=0,Y=U.length;G<Y;G++){const oe=U[G],I=n.get(oe);let Q=i.TEXTURE_2D;(u.isWebGL3DRenderTarget||u.isWebGLArrayRenderTarget)&&(Q=u.isWebGL3DRenderTarget?i.TEXTURE_3D:i.TEXTURE_2D_ARRAY),t.bindTexture(Q,I.__webglTexture),rt(Q,oe),bt(x.__webglFramebuffer,u,oe,i.COLOR_ATTACHMENT0+G,Q,0),M(oe)&&E(Q)}t.unbindTexture()}else{let G=i.TEXTURE_2D;if((u.isWebGL3DRenderTarget||u.isWebGLArrayRenderTarget)&&(G=u.isWebGL3DRenderTarget?i.TEXTURE_3D:i.TEXTURE_2D_ARRAY),t.bindTexture(G,N.__webglTexture),rt(G,y),y.mipmaps.length>0)for(let Y=0;Y<y.mipmaps.length;Y++)bt(x.__webglFramebuffer[Y],u,y,i.COLOR_ATTACHMENT0,G,Y);else bt(x.__webglFramebuffer,u,y,i.COLOR_ATTACHMENT0,G,0);M(y)?E(G):y.mipmaps.length>0&&i.texParameteri(G,i.TEXTURE_MAX_LEVEL,y.mipmaps.length-1),t.unbindTexture()}u.depthBuffer&&Xt(u)}function W(u){const y=u.textures;for(let x=0,N=y.length;x<N;x++){const U=y[x];if(M(U)&&U.mipmapsAutoUpdate===!0){const z=C(u),K=n.get(U).__webglTexture;t.bindTexture(z,K),E(z),t.unbindTexture()}}}const Ae=[];function Ke(u){if(u.samples>0){if(we(u)===!1){const y=u.textures,x=u.width,N=u.height;let U=i.COLOR_BUFFER_BIT;const z=u.stencilBuffer?i.DEPTH_STENCIL_ATTACHMENT:i.DEPTH_ATTACHMENT,K=n.get(u),G=y.length>1;if(G)for(let oe=0;oe<y.length;oe++)t.bindFramebuffer(i.FRAMEBUFFER,K.__webglMultisampledFramebuffer),i.framebufferRenderbuffer(i.FRAMEBUFFER,i.COLOR_ATTACHMENT0+oe,i.RENDERBUFFER,null),t.bindFramebuffer(i.FRAMEBUFFER,K.__webglFramebuffer),i.framebufferTexture2D(i.DRAW_FRAMEBUFFER,i.COLOR_ATTACHMENT0+oe,i.TEXTURE_2D,null,0);t.bindFramebuffer(i.READ_FRAMEBUFFER,K.__webglMultisampledFramebuffer),u.texture.mipmaps.length>0?t.bindFramebuffer(i.DRAW_FRAMEBUFFER,K.__webglFramebuffer[0]):t.bindFramebuffer(i.DRAW_FRAMEBUFFER,K.__webglFramebuffer);for(let oe=0;oe<y.length;oe++){if(u.resolveDepthBuffer&&(u.depthBuffer&&(U|=i.DEPTH_BUFFER_BIT),u.stencilBuffer&&u.resolveStencilBuffer&&(U|=i.STENCIL_BUFFER_BIT)),G){i.framebufferRenderbuffer(i.READ_FRAMEBUFFER,i.COLOR_ATTACHMENT0,i.RENDERBUFFER,K.__webglColorRenderbuffer[oe]);const I=n.get(y[oe]).__webglTexture;i.framebufferTexture2D(i.DRAW_FRAMEBUFFER,i.COLOR_ATTACHMENT0,i.TEXTURE_2D,I,0)}i.blitFramebuffer(0,0,x,N,0,0,x,N,U,i.NEAREST),c===!0&&(Ae.length=0,Ae.push(i.COLOR_ATTACHMENT0+oe),u.depthBuffer&&u.storeMultisampledDepthBuffer===!1&&Ae.push(z),i.invalidateFramebuffer(i.READ_FRAMEBUFFER,Ae))}if(t.bindFramebuffer(i.READ_FRAMEBUFFER,null),t.bindFramebuffer(i.DRAW_FRAMEBUFFER,null),G)for(let oe=0;oe<y.length;oe++){t.bindFramebuffer(i.FRAMEBUFFER,K.__webglMultisampledFramebuffer),i.framebufferRenderbuffer(i.FRAMEBUFFER,i.COLOR_ATTACHMENT0+oe,i.RENDERBUFFER,K.__webglColorRenderbuffer[oe]);const I=n.get(y[oe]).__webglTexture;t.bindFramebuffer(i.FRAMEBUFFER,K.__webglFramebuffer),i.framebufferTexture2D(i.DRAW_FRAMEBUFFER,i.COLOR_ATTACHMENT0+oe,i.TEXTURE_2D,I,0)}t.bindFramebuffer(i.DRAW_FRAMEBUFFER,K.__webglMultisampledFramebuffer)}else if(u.depthBuffer&&u.storeMultisampledDepthBuffer===!1&&c){const y=u.stencilBuffer?i.DEPTH_STENCIL_ATTACHMENT:i.DEPTH_ATTACHMENT;i.invalidateFramebuffer(i.DRAW_FRAMEBUFFER,[y])}}}function je(u){return Math.min(r.maxSamples,u.samples)}function we(u){const y=n.get(u);return u.samples>0&&e.has("WEBGL_multisampled_render_to_texture")===!0&&y.__useRenderToTexture!==!1}function St(u){const y=o.render.frame;h.get(u)!==y&&(h.set(u,y),u.update())}function Ne(u,y){const x=u.colorSpace,N=u.format,U=u.type;return u.isCompressedTexture===!0||u.isVideoTexture===!0||x!==Zl&&x!==qr&&(xt.getTransfer(x)===Ot?(N!==rr||U!==vi)&&Qe("WebGLTextures: sRGB encoded textures have to use RGBAFormat and UnsignedByteType."):wt("WebGLTextures: Unsupported texture color space:",x)),y}function Ye(u){return typeof HTMLImageElement<"u"&&u instanceof HTMLImageElement?(l.width=u.naturalWidth||u.width,l.height=u.naturalHeight||u.height):typeof VideoFrame<"u"&&u instanceof VideoFrame?(l.width=u.displayWidth,l.height=u.displayHeight):(l.width=u.width,l.height=u.height),l}this.allocateTextureUnit=he,this.resetTextureUnits=Z,this.getTextureUnits=ie,this.setTextureUnits=de,this.setTexture2D=_e,this.setTexture2DArray=xe,this.setTexture3D=me,this.setTextureCube=Me,this.rebindTextures=Bt,this.setupRenderTarget=qt,this.updateRenderTargetMipmap=W,this.updateMultisampleRenderTarget=Ke,this.setupDepthRenderbuffer=Xt,this.setupFrameBufferTexture=bt,this.useMultisampledRTT=we,this.dispose=q}function uT(i,e){function t(n,r=qr){let s;const o=xt.getTransfer(r);if(n===vi)return i.UNSIGNED_BYTE;if(n===Uf)return i.UNSIGNED_SHORT_4_4_4_4;if(n===Ff)return i.UNSIGNED_SHORT_5_5_5_1;if(n===J_)return i.UNSIGNED_INT_5_9_9_9_REV;if(n===Q_)return i.UNSIGNED_INT_10F_11F_11F_REV;if(n===Z_)return i.BYTE;if(n===j_)return i.SHORT;if(n===ma)return i.UNSIGNED_SHORT;if(n===Nf)return i.INT;if(n===ar)return i.UNSIGNED_INT;if(n===zi)return i.FLOAT;if(n===lr)return i.HALF_FLOAT;if(n===e0)return i.ALPHA;if(n===t0)return i.RGB;if(n===rr)return i.RGBA;if(n===Jr)return i.DEPTH_COMPONENT;if(n===$r)return i.DEPTH_STENCIL;if(n===Of)return i.RED;if(n===kf)return i.RED_INTEGER;if(n===Ms)return i.RG;if(n===Bf)return i.RG_INTEGER;if(n===zf)return i.RGBA_INTEGER;if(n===Cl||n===Pl||n===Ll||n===Dl)if(o===Ot)if(s=e.get("WEBGL_compressed_texture_s3tc_srgb"),s!==null){if(n===Cl)return s.COMPRESSED_SRGB_S3TC_DXT1_EXT;if(n===Pl)return s.COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT;if(n===Ll)return s.COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT;if(n===Dl)return s.COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT}else return null;else if(s=e.get("WEBGL_compressed_texture_s3tc"),s!==null){if(n===Cl)return s.COMPRESSED_RGB_S3TC_DXT1_EXT;if(n===Pl)return s.COMPRESSED_RGBA_S3TC_DXT1_EXT;if(n===Ll)return s.COMPRESSED_RGBA_S3TC_DXT3_EXT;if(n===Dl)return s.COMPRESSED_RGBA_S3TC_DXT5_EXT}else return null;if(n===Ch||n===Ph||n===Lh||n===Dh)if(s=e.get("WEBGL_compressed_texture_pvrtc"),s!==null){if(n===Ch)return s.COMPRESSED_RGB_PVRTC_4BPPV1_IMG;if(n===Ph)return s.COMPRESSED_RGB_PVRTC_2BPPV1_IMG;if(n===Lh)return s.COMPRESSED_RGBA_PVRTC_4BPPV1_IMG;if(n===Dh)return s.COMPRESSED_RGBA_PVRTC_2BPPV1_IMG}else return null;if(n===Ih||n===Nh||n===Uh||n===Fh||n===Oh||n===$l||n===kh)if(s=e.get("WEBGL_compressed_texture_etc"),s!==null){if(n===Ih||n===Nh)return o===Ot?s.COMPRESSED_SRGB8_ETC2:s.COMPRESSED_RGB8_ETC2;if(n===Uh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ETC2_EAC:s.COMPRESSED_RGBA8_ETC2_EAC;if(n===Fh)return s.COMPRESSED_R11_EAC;if(n===Oh)return s.COMPRESSED_SIGNED_R11_EAC;if(n===$l)return s.COMPRESSED_RG11_EAC;if(n===kh)return s.COMPRESSED_SIGNED_RG11_EAC}else return null;if(n===Bh||n===zh||n===Hh||n===Gh||n===Vh||n===Wh||n===Xh||n===qh||n===Yh||n===$h||n===Kh||n===Zh||n===jh||n===Jh)if(s=e.get("WEBGL_compressed_texture_astc"),s!==null){if(n===Bh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_4x4_KHR:s.COMPRESSED_RGBA_ASTC_4x4_KHR;if(n===zh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_5x4_KHR:s.COMPRESSED_RGBA_ASTC_5x4_KHR;if(n===Hh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_5x5_KHR:s.COMPRESSED_RGBA_ASTC_5x5_KHR;if(n===Gh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_6x5_KHR:s.COMPRESSED_RGBA_ASTC_6x5_KHR;if(n===Vh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_6x6_KHR:s.COMPRESSED_RGBA_ASTC_6x6_KHR;if(n===Wh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_8x5_KHR:s.COMPRESSED_RGBA_ASTC_8x5_KHR;if(n===Xh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_8x6_KHR:s.COMPRESSED_RGBA_ASTC_8x6_KHR;if(n===qh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_8x8_KHR:s.COMPRESSED_RGBA_ASTC_8x8_KHR;if(n===Yh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_10x5_KHR:s.COMPRESSED_RGBA_ASTC_10x5_KHR;if(n===$h)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_10x6_KHR:s.COMPRESSED_RGBA_ASTC_10x6_KHR;if(n===Kh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_10x8_KHR:s.COMPRESSED_RGBA_ASTC_10x8_KHR;if(n===Zh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_10x10_KHR:s.COMPRESSED_RGBA_ASTC_10x10_KHR;if(n===jh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_12x10_KHR:s.COMPRESSED_RGBA_ASTC_12x10_KHR;if(n===Jh)return o===Ot?s.COMPRESSED_SRGB8_ALPHA8_ASTC_12x12_KHR:s.COMPRESSED_RGBA_ASTC_12x12_KHR}else return null;if(n===Qh||n===ef||n===tf)if(s=e.get("EXT_texture_compression_bptc"),s!==null){if(n===Qh)return o===Ot?s.COMPRESSED_SRGB_ALPHA_BPTC_UNORM_EXT:s.COMPRESSED_RGBA_BPTC_UNORM_EXT;if(n===ef)return s.COMPRESSED_RGB_BPTC_SIGNED_FLOAT_EXT;if(n===tf)return s.COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT}else return null;if(n===nf||n===rf||n===Kl||n===sf)if(s=e.get("EXT_texture_compression_rgtc"),s!==null){if(n===nf)return s.COMPRESSED_RED_RGTC1_EXT;if(n===rf)return s.COMPRESSED_SIGNED_RED_RGTC1_EXT;if(n===Kl)return s.COMPRESSED_RED_GREEN_RGTC2_EXT;if(n===sf)return s.COMPRESSED_SIGNED_RED_GREEN_RGTC2_EXT}else return null;return n===xo?i.UNSIGNED_INT_24_8:i[n]!==void 0?i[n]:null}return{convert:t}}const hT=`
void main() {

	gl_Position = vec4( position, 1.0 );

}`,fT=`
uniform sampler2DArray depthColor;
uniform float depthWidth;
uniform float depthHeight;

void main() {

	vec2 coord = vec2( gl_FragCoord.x / depthWidth, gl_FragCoord.y / depthHeight );

	if ( coord.x >= 1.0 ) {

		gl_FragDepth = texture( depthColor, vec3( coord.x - 1.0, coord.y, 1 ) ).r;

	} else {

		gl_FragDepth = texture( depthColor, vec3( coord.x, coord.y, 0 ) ).r;

	}

}`;class dT{constructor(){this.texture=null,this.mesh=null,this.depthNear=0,this.depthFar=0}init(e,t){if(this.texture===null){const n=new _0(e.texture);(e.depthNear!==t.depthNear||e.depthFar!==t.depthFar)&&(this.depthNear=e.depthNear,this.depthFar=e.depthFar),this.texture=n}}getMesh(e){if(this.texture!==null&&this.mesh===null){const t=e.cameras[0].viewport,n=new Qr({vertexShader:hT,fragmentShader:fT,uniforms:{depthColor:{value:this.texture},depthWidth:{value:t.z},depthHeight:{value:t.w}}});this.mesh=new ze(new Ma(20,20),n)}return this.mesh}reset(){this.texture=null,this.mesh=null}getDepthTexture(){return this.texture}}class pT extends es{constructor(e,t){super();const n=this;let r=null,s=1,o=null,a="local-floor",c=1,l=null,h=null,d=null,f=null,p=null,_=null;const b=typeof XRWebGLBinding<"u",g=new dT,v={},S=t.getContextAttributes();let M=null,E=null;const C=[],A=[],m=new nt;let T=null,O=null;const D=new ki;D.viewport=new Wt;const F=new ki;F.viewport=new Wt;const V=[D,F],J=new MM;let k=null,q=null;this.cameraAutoUpdate=!0,this.enabled=!1,this.isPresenting=!1,this.getController=function(ae){let _e=C[ae];return _e===void 0&&(_e=new bu,C[ae]=_e),_e.getTargetRaySpace()},this.getControllerGrip=function(ae){let _e=C[ae];return _e===void 0&&(_e=new bu,C[ae]=_e),_e.getGripSpace()},this.getHand=function(ae){let _e=C[ae];return _e===void 0&&(_e=new bu,C[ae]=_e),_e.getHandSpace()};function re(ae){const _e=A.indexOf(ae.inputSource);if(_e===-1)return;const xe=C[_e];xe!==void 0&&(xe.update(ae.inputSource,ae.frame,l||o),xe.dispatchEvent({type:ae.type,data:ae.inputSource}))}function $(){r.removeEventListener("select",re),r.removeEventListener("selectstart",re),r.removeEventListener("selectend",re),r.removeEventListener("squeeze",re),r.removeEventListener("squeezestart",re),r.removeEventListener("squeezeend",re),r.removeEventListener("end",$),r.removeEventListener("inputsourceschange",se);for(let ae=0;ae<C.length;ae++){const _e=A[ae];_e!==null&&(A[ae]=null,C[ae].disconnect(_e))}k=null,q=null,g.reset();for(const ae in v)delete v[ae];if(e.setRenderTarget(M),p=null,f=null,d=null,r=null,E=null,he.stop(),n.isPresenting=!1,e.setPixelRatio(T),e.setSize(m.width,m.height,!1),O!==null){const ae=O.camera;ae.fov=O.fov,ae.zoom=O.zoom,ae.updateProjectionMatrix(),O=null}n.dispatchEvent({type:"sessionend"})}this.setFramebufferScaleFactor=function(ae){s=ae,n.isPresenting===!0&&Qe("WebXRManager: Cannot change framebuffer scale while presenting.")},this.setReferenceSpaceType=function(ae){a=ae,n.isPresenting===!0&&Qe("WebXRManager: Cannot change reference space type while presenting.")},this.getReferenceSpace=function(){return l||o},this.setReferenceSpace=function(ae){l=ae},this.getBaseLayer=function(){return f!==null?f:p},this.getBinding=function(){return d===null&&b&&(d=new XRWebGLBinding(r,t)),d},this.getFrame=function(){return _},this.getSession=function(){return r},this.setSession=async function(ae){if(r=ae,r!==null){if(M=e.getRenderTarget(),r.addEventListener("select",re),r.addEventListener("selectstart",re),r.addEventListener("selectend",re),r.addEventListener("squeeze",re),r.addEventListener("squeezestart",re),r.addEventListener("squeezeend",re),r.addEventListener("end",$),r.addEventListener("inputsourceschange",se),S.xrCompatible!==!0&&await t.makeXRCompatible(),T=e.getPixelRatio(),e.getSize(m),b&&"createProjectionLayer"in XRWebGLBinding.prototype){let xe=null,me=null,Me=null;S.depth&&(Me=S.stencil?t.DEPTH24_STENCIL8:t.DEPTH_COMPONENT24,xe=S.stencil?$r:Jr,me=S.stencil?xo:ar);const ke={colorFormat:t.RGBA8,depthFormat:Me,scaleFactor:s};d=this.getBinding(),f=d.createProjectionLayer(ke),r.updateRenderState({layers:[f]}),e.setPixelRatio(1),e.setSize(f.textureWidth,f.textureHeight,!1),E=new sr(f.textureWidth,f.textureHeight,{format:rr,type:vi,depthTexture:new yo(f.textureWidth,f.textureHeight,me,void 0,void 0,void 0,void 0,void 0,void 0,xe),stencilBuffer:S.stencil,colorSpace:e.outputColorSpace,samples:S.antialias?4:0,resolveDepthBuffer:f.ignoreDepthValues===!1,resolveStencilBuffer:f.ignoreDepthValues===!1,storeMultisampledDepthBuffer:f.ignoreDepthValues===!1,storeMultisampledStencilBuffer:f.ignoreDepthValues===!1})}else{const xe={antialias:S.antialias,alpha:!0,depth:S.depth,stencil:S.stencil,framebufferScaleFactor:s};p=new XRWebGLLayer(r,t,xe),r.updateRenderState({baseLayer:p}),e.setPixelRatio(1),e.setSize(p.framebufferWidth,p.framebufferHeight,!1),E=new sr(p.framebufferWidth,p.framebufferHeight,{format:rr,type:vi,colorSpace:e.outputColorSpace,stencilBuffer:S.stencil,resolveDepthBuffer:p.ignoreDepthValues===!1,resolveStencilBuffer:p.ignoreDepthValues===!1,storeMultisampledDepthBuffer:p.ignoreDepthValues===!1,storeMultisampledStencilBuffer:p.ignoreDepthValues===!1})}E.isXRRenderTarget=!0,this.setFoveation(c),l=null,o=await r.requestReferenceSpace(a),he.setContext(r),he.start(),n.isPresenting=!0,n.dispatchEvent({type:"sessionstart"})}},this.getEnvironmentBlendMode=function(){if(r!==null)return r.environmentBlendMode},this.getDepthTexture=function(){return g.getDepthTexture()};function se(ae){for(let _e=0;_e<ae.removed.length;_e++){const xe=ae.removed[_e],me=A.indexOf(xe);me>=0&&(A[me]=null,C[me].disconnect(xe))}for(let _e=0;_e<ae.added.length;_e++){const xe=ae.added[_e];let me=A.indexOf(xe);if(me===-1){for(let ke=0;ke<C.length;ke++)if(ke>=A.length){A.push(xe),me=ke;break}else if(A[ke]===null){A[ke]=xe,me=ke;break}if(me===-1)break}const Me=C[me];Me&&Me.connect(xe)}}function ne(ae,_e){_e===null?ae.matrixWorld.copy(ae.matrix):ae.matrixWorld.multiplyMatrices(_e.matrixWorld,ae.matrix),ae.matrixWorldInverse.copy(ae.matrixWorld).invert()}this.updateCamera=function(ae){if(r===null)return;let _e=ae.near,xe=ae.far;g.texture!==null&&(g.depthNear>0&&(_e=g.depthNear),g.depthFar>0&&(xe=g.depthFar)),J.near=F.near=D.near=_e,J.far=F.far=D.far=xe,(k!==J.near||q!==J.far)&&(r.updateRenderState({depthNear:J.near,depthFar:J.far}),k=J.near,q=J.far),J.layers.mask=ae.layers.mask|6,D.layers.mask=J.layers.mask&-5,F.layers.mask=J.layers.mask&-3;const me=ae.parent,Me=J.cameras;ne(J,me);for(let ke=0;ke<Me.length;ke++)ne(Me[ke],me);J.projectionMatrix.copy(D.projectionMatrix),J.projectionMatrixInverse.copy(D.projectionMatrixInverse),O===null&&ae.isPerspectiveCamera&&(O={camera:ae,fov:ae.fov,zoom:ae.zoom}),Z(ae,J,me)};function Z(ae,_e,xe){xe===null?ae.matrix.copy(_e.matrixWorld):(ae.matrix.copy(xe.matrixWorld),ae.matrix.invert(),ae.matrix.multiply(_e.matrixWorld)),ae.matrix.decompose(ae.position,ae.quaternion,ae.scale),ae.updateMatrixWorld(!0),ae.projectionMatrix.copy(_e.projectionMatrix),ae.projectionMatrixInverse.copy(_e.projectionMatrixInverse),ae.isPerspectiveCamera&&(ae.fov=_a*2*Math.atan(1/ae.projectionMatrix.elements[5]),ae.zoom=1)}this.getCamera=function(){return J},this.getFoveation=function(){if(!(f===null&&p===null))return c},this.setFoveation=function(ae){c=ae,f!==null&&(f.fixedFoveation=ae),p!==null&&p.fixedFoveation!==void 0&&(p.fixedFoveation=ae)},this.hasDepthSensing=function(){return g.texture!==null},this.getDepthSensingMesh=function(){return g.getMesh(J)},this.getCameraTexture=function(ae){return v[ae]};let ie=null;function de(ae,_e){if(h=_e.getViewerPose(l||o),_=_e,h!==null){const xe=h.views;p!==null&&(e.setRenderTargetFramebuffer(E,p.framebuffer),e.setRenderTarget(E));let me=!1;xe.length!==J.cameras.length&&(J.cameras.length=0,me=!0);for(let Fe=0;Fe<xe.length;Fe++){const rt=xe[Fe];let Xe=null;if(p!==null)Xe=p.getViewport(rt);else{const At=d.getViewSubImage(f,rt);Xe=At.viewport,Fe===0&&(e.setRenderTargetTextures(E,At.colorTexture,At.depthStencilTexture),e.setRenderTarget(E))}let Ze=V[Fe];Ze===void 0&&(Ze=new ki,Ze.layers.enable(Fe),Ze.viewport=new Wt,V[Fe]=Ze),Ze.matrix.fromArray(rt.transform.matrix),Ze.matrix.decompose(Ze.position,Ze.quaternion,Ze.scale),Ze.projectionMatrix.fromArray(rt.projectionMatrix),Ze.projectionMatrixInverse.copy(Ze.projectionMatrix).invert(),Ze.viewport.set(Xe.x,Xe.y,Xe.width,Xe.height),Fe===0&&(J.matrix.copy(Ze.matrix),J.matrix.decompose(J.position,J.quaternion,J.scale)),me===!0&&J.cameras.push(Ze)}const Me=r.enabledFeatures;if(Me&&Me.includes("depth-sensing")&&r.depthUsage=="gpu-optimized"&&b){d=n.getBinding();const Fe=d.getDepthInformation(xe[0]);Fe&&Fe.isValid&&Fe.texture&&g.init(Fe,r.renderState)}if(Me&&Me.includes("camera-access")&&b){e.state.unbindTexture(),d=n.getBinding();for(let Fe=0;Fe<xe.length;Fe++){const rt=xe[Fe].camera;if(rt){let Xe=v[rt];Xe||(Xe=new _0,v[rt]=Xe);const Ze=d.getCameraImage(rt);Xe.sourceTexture=Ze}}}}for(let xe=0;xe<C.length;xe++){const me=A[xe],Me=C[xe];me!==null&&Me!==void 0&&Me.update(me,_e,l||o)}ie&&ie(ae,_e),_e.detectedPlanes&&n.dispatchEvent({type:"planesdetected",data:_e}),_=null}const he=new b0;he.setAnimationLoop(de),this.setAnimationLoop=function(ae){ie=ae},this.dispose=function(){}}}const mT=new yt,I0=new at;I0.set(-1,0,0,0,1,0,0,0,1);function gT(i,e){function t(g,v){g.matrixAutoUpdate===!0&&g.updateMatrix(),v.value.copy(g.matrix)}function n(g,v){v.color.getRGB(g.fogColor.value,v0(i)),v.isFog?(g.fogNear.value=v.near,g.fogFar.value=v.far):v.isFogExp2&&(g.fogDensity.value=v.density)}function r(g,v,S,M,E){v.isNodeMaterial?v.uniformsNeedUpdate=!1:v.isMeshBasicMaterial?s(g,v):v.isMeshLambertMaterial?(s(g,v),v.envMap&&(g.envMapIntensity.value=v.envMapIntensity)):v.isMeshToonMaterial?(s(g,v),d(g,v)):v.isMeshPhongMaterial?(s(g,v),h(g,v),v.envMap&&(g.envMapIntensity.value=v.envMapIntensity)):v.isMeshStandardMaterial?(s(g,v),f(g,v),v.isMeshPhysicalMaterial&&p(g,v,E)):v.isMeshMatcapMaterial?(s(g,v),_(g,v)):v.isMeshDepthMaterial?s(g,v):v.isMeshDistanceMaterial?(s(g,v),b(g,v)):v.isMeshNormalMaterial?s(g,v):v.isLineBasicMaterial?(o(g,v),v.isLineDashedMaterial&&a(g,v)):v.isPointsMaterial?c(g,v,S,M):v.isSpriteMaterial?l(g,v):v.isShadowMaterial?(g.color.value.copy(v.color),g.opacity.value=v.opacity):v.isShaderMaterial&&(v.uniformsNeedUpdate=!1)}function s(g,v){g.opacity.value=v.opacity,v.color&&g.diffuse.value.copy(v.color),v.emissive&&g.emissive.value.copy(v.emissive).multiplyScalar(v.emissiveIntensity),v.map&&(g.map.value=v.map,t(v.map,g.mapTransform)),v.alphaMap&&(g.alphaMap.value=v.alphaMap,t(v.alphaMap,g.alphaMapTransform)),v.bumpMap&&(g.bumpMap.value=v.bumpMap,t(v.bumpMap,g.bumpMapTransform),g.bumpScale.value=v.bumpScale,v.side===ci&&(g.bumpScale.value*=-1)),v.normalMap&&(g.normalMap.value=v.normalMap,t(v.normalMap,g.normalMapTransform),g.normalScale.value.copy(v.normalScale),v.side===ci&&g.normalScale.value.negate()),v.displacementMap&&(g.displacementMap.value=v.displacementMap,t(v.displacementMap,g.displacementMapTransform),g.displacementScale.value=v.displacementScale,g.displacementBias.value=v.displacementBias),v.emissiveMap&&(g.emissiveMap.value=v.emissiveMap,t(v.emissiveMap,g.emissiveMapTransform)),v.specularMap&&(g.specularMap.value=v.specularMap,t(v.specularMap,g.specularMapTransform)),v.alphaTest>0&&(g.alphaTest.value=v.alphaTest);const S=e.get(v),M=S.envMap,E=S.envMapRotation;M&&(g.envMap.value=M,g.envMapRotation.value.setFromMatrix4(mT.makeRotationFromEuler(E)).transpose(),M.isCubeTexture&&M.isRenderTargetTexture===!1&&g.envMapRotation.value.premultiply(I0),g.reflectivity.value=v.reflectivity,g.ior.value=v.ior,g.refractionRatio.value=v.refractionRatio),v.lightMap&&(g.lightMap.value=v.lightMap,g.lightMapIntensity.value=v.lightMapIntensity,t(v.lightMap,g.lightMapTransform)),v.aoMap&&(g.aoMap.value=v.aoMap,g.aoMapIntensity.value=v.aoMapIntensity,t(v.aoMap,g.aoMapTransform))}function o(g,v){g.diffuse.value.copy(v.color),g.opacity.value=v.opacity,v.map&&(g.map.value=v.map,t(v.map,g.mapTransform))}function a(g,v){g.dashSize.value=v.dashSize,g.totalSize.value=v.dashSize+v.gapSize,g.scale.value=v.scale}function c(g,v,S,M){g.diffuse.value.copy(v.color),g.opacity.value=v.opacity,g.size.value=v.size*S,g.scale.value=M*.5,v.map&&(g.map.value=v.map,t(v.map,g.uvTransform)),v.alphaMap&&(g.alphaMap.value=v.alphaMap,t(v.alphaMap,g.alphaMapTransform)),v.alphaTest>0&&(g.alphaTest.value=v.alphaTest)}function l(g,v){g.diffuse.value.copy(v.color),g.opacity.value=v.opacity,g.rotation.value=v.rotation,v.map&&(g.map.value=v.map,t(v.map,g.mapTransform)),v.alphaMap&&(g.alphaMap.value=v.alphaMap,t(v.alphaMap,g.alphaMapTransform)),v.alphaTest>0&&(g.alphaTest.value=v.alphaTest)}function h(g,v){g.specular.value.copy(v.specular),g.shininess.value=Math.max(v.shininess,1e-4)}function d(g,v){v.gradientMap&&(g.gradientMap.value=v.gradientMap)}function f(g,v){g.metalness.value=v.metalness,v.metalnessMap&&(g.metalnessMap.value=v.metalnessMap,t(v.metalnessMap,g.metalnessMapTransform)),g.roughness.value=v.roughness,v.roughnessMap&&(g.roughnessMap.value=v.roughnessMap,t(v.roughnessMap,g.roughnessMapTransform)),v.envMap&&(g.envMapIntensity.value=v.envMapIntensity)}function p(g,v,S){g.ior.value=v.ior,v.diffuseRoughness>0&&(g.diffuseRoughness.value=v.diffuseRoughness,v.diffuseRoughnessMap&&(g.diffuseRoughnessMap.value=v.diffuseRoughnessMap,t(v.diffuseRoughnessMap,g.diffuseRoughnessMapTransform))),v.sheen>0&&(g.sheenColor.value.copy(v.sheenColor).multiplyScalar(v.sheen),g.sheenRoughness.value=v.sheenRoughness,v.sheenColorMap&&(g.sheenColorMap.value=v.sheenColorMap,t(v.sheenColorMap,g.sheenColorMapTransform)),v.sheenRoughnessMap&&(g.sheenRoughnessMap.value=v.sheenRoughnessMap,t(v.sheenRoughnessMap,g.sheenRoughnessMapTransform))),v.clearcoat>0&&(g.clearcoat.value=v.clearcoat,g.clearcoatRoughness.value=v.clearcoatRoughness,v.clearcoatMap&&(g.clearcoatMap.value=v.clearcoatMap,t(v.clearcoatMap,g.clearcoatMapTransform)),v.clearcoatRoughnessMap&&(g.clearcoatRoughnessMap.value=v.clearcoatRoughnessMap,t(v.clearcoatRoughnessMap,g.clearcoatRoughnessMapTransform)),v.clearcoatNormalMap&&(g.clearcoatNormalMap.value=v.clearcoatNormalMap,t(v.clearcoatNormalMap,g.clearcoatNormalMapTransform),g.clearcoatNormalScale.value.copy(v.clearcoatNormalScale),v.side===ci&&g.clearcoatNormalScale.value.negate())),v.dispersion>0&&(g.dispersion.value=v.dispersion),v.retroreflectivity>0&&(g.retroreflectivity.value=v.retroreflectivity),v.iridescence>0&&(g.iridescence.value=v.iridescence,g.iridescenceIOR.value=v.iridescenceIOR,g.iridescenceThicknessMinimum.value=v.iridescenceThicknessMinimum,g.iridescenceThicknessMaximum.value=v.iridescenceThicknessMaximum,v.iridescenceMap&&(g.iridescenceMap.value=v.iridescenceMap,t(v.iridescenceMap,g.iridescenceMapTransform)),v.iridescenceThicknessMap&&(g.iridescenceThicknessMap.value=v.iridescenceThicknessMap,t(v.iridescenceThicknessMap,g.iridescenceThicknessMapTransform))),v.transmission>0&&(g.transmission.value=v.transmission,g.transmissionSamplerMap.value=S.texture,g.transmissionSamplerSize.value.set(S.width,S.height),v.transmissionMap&&(g.transmissionMap.value=v.transmissionMap,t(v.transmissionMap,g.transmissionMapTransform)),g.thickness.value=v.thickness,v.thicknessMap&&(g.thicknessMap.value=v.thicknessMap,t(v.thicknessMap,g.thicknessMapTransform)),g.attenuationDistance.value=v.attenuationDistance,g.attenuationColor.value.copy(v.attenuationColor)),v.anisotropy>0&&(g.anisotropyVector.value.set(v.anisotropy*Math.cos(v.anisotropyRotation),v.anisotropy*Math.sin(v.anisotropyRotation)),v.anisotropyMap&&(g.anisotropyMap.value=v.anisotropyMap,t(v.anisotropyMap,g.anisotropyMapTransform))),g.specularIntensity.value=v.specularIntensity,g.specularColor.value.copy(v.specularColor),v.specularColorMap&&(g.specularColorMap.value=v.specularColorMap,t(v.specularColorMap,g.specularColorMapTransform)),v.specularIntensityMap&&(g.specularIntensityMap.value=v.specularIntensityMap,t(v.specularIntensityMap,g.specularIntensityMapTransform))}function _(g,v){v.matcap&&(g.matcap.value=v.matcap)}function b(g,v){const S=e.get(v).light;g.referencePosition.value.setFromMatrixPosition(S.matrixWorld),g.nearDistance.value=S.shadow.camera.near,g.farDistance.value=S.shadow.camera.far}return{refreshFogUniforms:n,refreshMaterialUniforms:r}}function _T(i,e,t,n){let r={},s={};function o(S,M){const E=M.program;n.uniformBlockBinding(S,E,r[S.id])}function a(S,M){let E=r[S.id];E===void 0&&(_(S),E=c(S),r[S.id]=E,S.addEventListener("dispose",g));const C=M.program;n.updateUBOMapping(S,C);const A=e.render.frame;s[S.id]!==A&&(l(S),s[S.id]=A)}function c(S){const M=i.createBuffer(),E=S.__size,C=S.usage;return i.bindBuffer(i.UNIFORM_BUFFER,M),i.bufferData(i.UNIFORM_BUFFER,E,C),i.bindBuffer(i.UNIFORM_BUFFER,null),M}function l(S){const M=r[S.id],E=S.uniforms,C=S.__cache;i.bindBuffer(i.UNIFORM_BUFFER,M);for(let A=0,m=E.length;A<m;A++){const T=E[A];if(Array.isArray(T))for(let O=0,D=T.length;O<D;O++)h(T[O],A,O,C);else h(T,A,0,C)}i.bindBuffer(i.UNIFORM_BUFFER,null)}function h(S,M,E,C){if(f(S,M,E,C)===!0){const A=S.__offset,m=S.value;if(Array.isArray(m)){let T=0;for(let O=0;O<m.length;O++){const D=m[O],F=b(D,!0);d(D,S.__data,T),T+=F.storage/Float32Array.BYTES_PER_ELEMENT}}else d(m,S.__data,0);i.bufferSubData(i.UNIFORM_BUFFER,A,S.__data)}}function d(S,M,E){typeof S=="number"||typeof S=="boolean"?M[E]=S:S.isMatrix3?(M[E]=S.elements[0],M[E+1]=S.elements[1],M[E+2]=S.elements[2],M[E+3]=0,M[E+4]=S.elements[3],M[E+5]=S.elements[4],M[E+6]=S.elements[5],M[E+7]=0,M[E+8]=S.elements[6],M[E+9]=S.elements[7],M[E+10]=S.elements[8],M[E+11]=0):ArrayBuffer.isView(S)?M.set(S.subarray(0,M.length-E),E):S.toArray(M,E)}function f(S,M,E,C){const A=S.value,m=M+"_"+E;if(Array.isArray(A)){C[m]===void 0&&(C[m]=[]);const T=C[m];let O=!1;for(let D=0;D<A.length;D++)p(A[D],T,D)===!0&&(O=!0);return O}return p(A,C,m)}function p(S,M,E){if(M[E]===void 0)return typeof S=="number"||typeof S=="boolean"?M[E]=S:ArrayBuffer.isView(S)?M[E]=S.slice():M[E]=S.clone(),!0;{const C=M[E];if(typeof S=="number"||typeof S=="boolean"){if(C!==S)return M[E]=S,!0}else{if(ArrayBuffer.isView(S))return!0;if(C.equals(S)===!1)return C.copy(S),!0}}return!1}function _(S){const M=S.uniforms;let E=0;const C=16;for(let m=0,T=M.length;m<T;m++){const O=Array.isArray(M[m])?M[m]:[M[m]];for(let D=0,F=O.length;D<F;D++){const V=O[D],J=Array.isArray(V.value)?V.value:[V.value],k=Array.isArray(M[m])||Array.isArray(V.value);let q=E;for(let $=0,se=J.length;$<se;$++){const ne=J[$],Z=b(ne,k),ie=E%C,de=ie%Z.boundary,he=ie+de;E+=de,he!==0&&C-he<Z.storage&&(E+=C-he),$===0&&(q=E),E+=Z.storage}const re=V.type==="int"?Int32Array:V.type==="uint"?Uint32Array:Float32Array;V.__data=new re((E-q)/Float32Array.BYTES_PER_ELEMENT),V.__offset=q}}const A=E%C;return A>0&&(E+=C-A),S.__size=E,S.__cache={},this}function b(S,M){const E={boundary:0,storage:0};return typeof S=="number"||typeof S=="boolean"?(E.boundary=4,E.storage=4):S.isVector2?(E.boundary=8,E.storage=8):S.isVector3||S.isColor?(E.boundary=16,E.storage=12):S.isVector4?(E.boundary=16,E.storage=16):S.isMatrix3?(E.boundary=16,E.storage=48):S.isMatrix4?(E.boundary=16,E.storage=64):S.isTexture?Qe("WebGLRenderer: Texture samplers can not be part of an uniforms group."):ArrayBuffer.isView(S)?(E.boundary=16,E.storage=S.byteLength):Qe("WebGLRenderer: Unsupported uniform value type.",S),M===!0&&(E.boundary=16,E.storage=Math.ceil(E.storage/16)*16),E}function g(S){const M=S.target;M.removeEventListener("dispose",g),i.deleteBuffer(r[M.id]),delete r[M.id],delete s[M.id]}function v(){for(const S in r)i.deleteBuffer(r[S]);r={},s={}}return{bind:o,update:a,dispose:v}}const vT=new Uint16Array([12469,15057,12620,14925,13266,14620,13807,14376,14323,13990,14545,13625,14713,13328,14840,12882,14931,12528,14996,12233,15039,11829,15066,11525,15080,11295,15085,10976,15082,10705,15073,10495,13880,14564,13898,14542,13977,14430,14158,14124,14393,13732,14556,13410,14702,12996,14814,12596,14891,12291,14937,11834,14957,11489,14958,11194,14943,10803,14921,10506,14893,10278,14858,9960,14484,14039,14487,14025,14499,13941,14524,13740,14574,13468,14654,13106,14743,12678,14818,12344,14867,11893,14889,11509,14893,11180,14881,10751,14852,10428,14812,10128,14765,9754,14712,9466,14764,13480,14764,13475,14766,13440,14766,13347,14769,13070,14786,12713,14816,12387,14844,11957,14860,11549,14868,11215,14855,10751,14825,10403,14782,10044,14729,9651,14666,9352,14599,9029,14967,12835,14966,12831,14963,12804,14954,12723,14936,12564,14917,12347,14900,11958,14886,11569,14878,11247,14859,10765,14828,10401,14784,10011,14727,9600,14660,9289,14586,8893,14508,8533,15111,12234,15110,12234,15104,12216,15092,12156,15067,12010,15028,11776,14981,11500,14942,11205,14902,10752,14861,10393,14812,9991,14752,9570,14682,9252,14603,8808,14519,8445,14431,8145,15209,11449,15208,11451,15202,11451,15190,11438,15163,11384,15117,11274,15055,10979,14994,10648,14932,10343,14871,9936,14803,9532,14729,9218,14645,8742,14556,8381,14461,8020,14365,7603,15273,10603,15272,10607,15267,10619,15256,10631,15231,10614,15182,10535,15118,10389,15042,10167,14963,9787,14883,9447,14800,9115,14710,8665,14615,8318,14514,7911,14411,7507,14279,7198,15314,9675,15313,9683,15309,9712,15298,9759,15277,9797,15229,9773,15166,9668,15084,9487,14995,9274,14898,8910,14800,8539,14697,8234,14590,7790,14479,7409,14367,7067,14178,6621,15337,8619,15337,8631,15333,8677,15325,8769,15305,8871,15264,8940,15202,8909,15119,8775,15022,8565,14916,8328,14804,8009,14688,7614,14569,7287,14448,6888,14321,6483,14088,6171,15350,7402,15350,7419,15347,7480,15340,7613,15322,7804,15287,7973,15229,8057,15148,8012,15046,7846,14933,7611,14810,7357,14682,7069,14552,6656,14421,6316,14251,5948,14007,5528,15356,5942,15356,5977,15353,6119,15348,6294,15332,6551,15302,6824,15249,7044,15171,7122,15070,7050,14949,6861,14818,6611,14679,6349,14538,6067,14398,5651,14189,5311,13935,4958,15359,4123,15359,4153,15356,4296,15353,4646,15338,5160,15311,5508,15263,5829,15188,6042,15088,6094,14966,6001,14826,5796,14678,5543,14527,5287,14377,4985,14133,4586,13869,4257,15360,1563,15360,1642,15358,2076,15354,2636,15341,3350,15317,4019,15273,4429,15203,4732,15105,4911,14981,4932,14836,4818,14679,4621,14517,4386,14359,4156,14083,3795,13808,3437,15360,122,15360,137,15358,285,15355,636,15344,1274,15322,2177,15281,2765,15215,3223,15120,3451,14995,3569,14846,3567,14681,3466,14511,3305,14344,3121,14037,2800,13753,2467,15360,0,15360,1,15359,21,15355,89,15346,253,15325,479,15287,796,15225,1148,15133,1492,15008,1749,14856,1882,14685,1886,14506,1783,14324,1608,13996,1398,13702,1183]);let ji=null;function xT(){return ji===null&&(ji=new d0(vT,16,16,Ms,lr),ji.name="DFG_LUT",ji.minFilter=li,ji.magFilter=li,ji.wrapS=Mr,ji.wrapT=Mr,ji.generateMipmaps=!1,ji.needsUpdate=!0),ji}class yT{constructor(e={}){const{canvas:t=SS(),context:n=null,depth:r=!0,stencil:s=!1,alpha:o=!1,antialias:a=!1,premultipliedAlpha:c=!0,preserveDrawingBuffer:l=!1,powerPreference:h="default",failIfMajorPerformanceCaveat:d=!1,reversedDepthBuffer:f=!1,outputBufferType:p=vi}=e;this.isWebGLRenderer=!0;let _;if(n!==null){if(typeof WebGLRenderingContext<"u"&&n instanceof WebGLRenderingContext)throw new Error("THREE.WebGLRenderer: WebGL 1 is not supported since r163.");_=n.getContextAttributes().alpha}else _=o;const b=p,g=new Set([zf,Bf,kf]),v=new Set([vi,ar,ma,xo,Uf,Ff]),S=new Uint32Array(4),M=new Int32Array(4),E={textures:[],min:[],max:[],resolution:[]};let C=null,A=null;const m=[],T=[];let O=null;this.domElement=t,this.debug={checkShaderErrors:!0,diagnostics:{keywords:!1},onShaderError:null},this.autoClear=!0,this.autoClearColor=!0,this.autoClearDepth=!0,this.autoClearStencil=!0,this.sortObjects=!0,this.clippingPlanes=[],this.localClippingEnabled=!1,this.toneMapping=wr,this.toneMappingExposure=1,this.transmissionResolutionScale=1;const D=this;let F=!1,V=null,J=null,k=null,q=null;this._outputColorSpace=Ti;let re=0,$=0,se=null,ne=-1,Z=null;const ie=new Wt,de=new Wt;let he=null;const ae=new ht(0);let _e=0,xe=t.width,me=t.height,Me=1,ke=null,et=null;const Fe=new Wt(0,0,xe,me),rt=new Wt(0,0,xe,me);let Xe=!1;const Ze=new va,At=new Yf;let Rt=!1,It=!1;const bt=new yt,rn=new X,ft=new Wt,Xt={background:null,fog:null,environment:null,overrideMaterial:null,isScene:!0};let Bt=!1;function qt(){return se===null?Me:1}let W=n;function Ae(L,j){return t.getContext(L,j)}let Ke,je,we,St,Ne,Ye,u,y,x,N,U,z,K,G,Y,oe,I,Q,te,ye,pe,ve,Ee;try{const L={alpha:!0,depth:r,stencil:s,antialias:a,premultipliedAlpha:c,preserveDrawingBuffer:l,powerPreference:h,failIfMajorPerformanceCaveat:d};if("setAttribute"in t&&t.setAttribute("data-engine",`three.js r${Df}`),t.addEventListener("webglcontextlost",Ve,!1),t.addEventListener("webglcontextrestored",tt,!1),t.addEventListener("webglcontextcreationerror",Pe,!1),W===null){const j="webgl2";if(W=Ae(j,L),W===null)throw Ae(j)?new Error("THREE.WebGLRenderer: Error creating WebGL context with your selected attributes."):new Error("THREE.WebGLRenderer: Error creating WebGL context.")}Ue()}catch(L){throw t.removeEventListener("webglcontextlost",Ve,!1),t.removeEventListener("webglcontextrestored",tt,!1),t.removeEventListener("webglcontextcreationerror",Pe,!1),wt("WebGLRenderer: "+L.message),L}function Ue(){Ke=new bw(W),Ke.init(),pe=new uT(W,Ke),je=new fw(W,Ke,e,pe),we=new lT(W,Ke),je.reversedDepthBuffer&&f&&we.buffers.depth.setReversed(!0),J=W.createFramebuffer(),k=W.createFramebuffer(),q=W.createFramebuffer(),St=new Tw(W),Ne=new $1,Ye=new cT(W,Ke,we,Ne,je,pe,St),u=new Mw(D),y=new RM(W),ve=new uw(W,y),x=new Ew(W,y,St,ve),N=new Rw(W,x,y,ve,St),Q=new Aw(W,je,Ye),Y=new dw(Ne),U=new Y1(D,u,Ke,je,ve,Y),z=new gT(D,Ne),K=new Z1,G=new nT(Ke),I=new cw(D,u,we,N,_,c),oe=new aT(D,N,je),Ee=new _T(W,St,je,we),te=new hw(W,Ke,St),ye=new ww(W,Ke,St),St.programs=U.programs,D.capabilities=je,D.extensions=Ke,D.properties=Ne,D.renderLists=K,D.shadowMap=oe,D.state=we,D.info=St}b!==vi&&(O=new Pw(b,t.width,t.height,a,r,s));const Se=new pT(D,W);this.xr=Se,this.getContext=function(){return W},this.getContextAttributes=function(){return W.getContextAttributes()},this.forceContextLoss=function(){const L=Ke.get("WEBGL_lose_context");L&&L.loseContext()},this.forceContextRestore=function(){const L=Ke.get("WEBGL_lose_context");L&&L.restoreContext()},this.getPixelRatio=function(){return Me},this.setPixelRatio=function(L){L!==void 0&&(Me=L,this.setSize(xe,me,!1))},this.getSize=function(L){return L.set(xe,me)},this.setSize=function(L,j,fe=!0){if(Se.isPresenting){Qe("WebGLRenderer: Can't change size while VR device is presenting.");return}xe=L,me=j,t.width=Math.floor(L*Me),t.height=Math.floor(j*Me),fe===!0&&(t.style.width=L+"px",t.style.height=j+"px"),O!==null&&O.setSize(t.width,t.height),this.setViewport(0,0,L,j)},this.getDrawingBufferSize=function(L){return L.set(xe*Me,me*Me).floor()},this.setDrawingBufferSize=function(L,j,fe){xe=L,me=j,Me=fe,t.width=Math.floor(L*fe),t.height=Math.floor(j*fe),this.setViewport(0,0,L,j)},this.setEffects=function(L){if(b===vi){wt("WebGLRenderer: setEffects() requires outputBufferType set to HalfFloatType or FloatType.");return}if(L){for(let j=0;j<L.length;j++)if(L[j].isOutputPass===!0){Qe("WebGLRenderer: OutputPass is not needed in setEffects(). Tone mapping and color space conversion are applied automatically.");break}}O.setEffects(L||[])},this.getCurrentViewport=function(L){return L.copy(ie)},this.getViewport=function(L){return L.copy(Fe)},this.setViewport=function(L,j,fe,le){L.isVector4?Fe.set(L.x,L.y,L.z,L.w):Fe.set(L,j,fe,le),we.viewport(ie.copy(Fe).multiplyScalar(qt()).round())},this.getScissor=function(L){return L.copy(rt)},this.setScissor=function(L,j,fe,le){L.isVector4?rt.set(L.x,L.y,L.z,L.w):rt.set(L,j,fe,le),we.scissor(de.copy(rt).multiplyScalar(qt()).round())},this.getScissorTest=function(){return Xe},this.setScissorTest=function(L){we.setScissorTest(Xe=L)},this.setOpaqueSort=function(L){ke=L},this.setTransparentSort=function(L){et=L},this.getClearColor=function(L){return L.copy(I.getClearColor())},this.setClearColor=function(){I.setClearColor(...arguments)},this.getClearAlpha=function(){return I.getClearAlpha()},this.setClearAlpha=function(){I.setClearAlpha(...arguments)},this.clear=function(L=!0,j=!0,fe=!0){let le=0;if(L){let ce=!1;if(se!==null){const Re=se.texture.format;ce=g.has(Re)}if(ce){const Re=se.texture.type,Le=v.has(Re),Ce=I.getClearColor(),Ie=I.getClearAlpha(),qe=Ce.r,it=Ce.g,dt=Ce.b;Le?(S[0]=qe,S[1]=it,S[2]=dt,S[3]=Ie,W.clearBufferuiv(W.COLOR,0,S)):(M[0]=qe,M[1]=it,M[2]=dt,M[3]=Ie,W.clearBufferiv(W.COLOR,0,M))}else le|=W.COLOR_BUFFER_BIT}j&&(le|=W.DEPTH_BUFFER_BIT,this.state.buffers.depth.setMask(!0)),fe&&(le|=W.STENCIL_BUFFER_BIT,this.state.buffers.stencil.setMask(4294967295)),le!==0&&W.clear(le)},this.clearColor=function(){this.clear(!0,!1,!1)},this.clearDepth=function(){this.clear(!1,!0,!1)},this.clearStencil=function(){this.clear(!1,!1,!0)},this.setNodesHandler=function(L){L.setRenderer(this),V=L},this.dispose=function(){t.removeEventListener("webglcontextlost",Ve,!1),t.removeEventListener("webglcontextrestored",tt,!1),t.removeEventListener("webglcontextcreationerror",Pe,!1),I.dispose(),K.dispose(),G.dispose(),Ye.dispose(),Ne.dispose(),u.dispose(),N.dispose(),x.dispose(),ve.dispose(),Ee.dispose(),U.dispose(),Se.dispose(),Se.removeEventListener("sessionstart",Ea),Se.removeEventListener("sessionend",Gi),ur.stop()};function Ve(L){L.preventDefault(),Ql("WebGLRenderer: Context Lost."),F=!0}function tt(){Ql("WebGLRenderer: Context Restored."),F=!1;const L=St.autoReset,j=oe.enabled,fe=oe.autoUpdate,le=oe.needsUpdate,ce=oe.type;Ue(),St.autoReset=L,oe.enabled=j,oe.autoUpdate=fe,oe.needsUpdate=le,oe.type=ce}function Pe(L){wt("WebGLRenderer: A WebGL context could not be created. Reason: ",L.statusMessage)}function lt(L){const j=L.target;j.removeEventListener("dispose",lt),Yt(j)}function Yt(L){$n(L),Ne.remove(L)}function $n(L){const j=Ne.get(L).programs;j!==void 0&&(j.forEach(function(fe){U.releaseProgram(fe)}),L.isShaderMaterial&&U.releaseShaderCache(L))}this.renderBufferDirect=function(L,j,fe,le,ce,Re){j===null&&(j=Xt);const Le=ce.isMesh&&ce.matrixWorld.determinantAffine()<0,Ce=Co(L,j,fe,le,ce);we.setMaterial(le,Le);let Ie=fe.index,qe=1;if(le.wireframe===!0){if(Ie=x.getWireframeAttribute(fe),Ie===void 0)return;qe=2}const it=fe.drawRange,dt=fe.attributes.position;let We=it.start*qe,pt=(it.start+it.count)*qe;Re!==null&&(We=Math.max(We,Re.start*qe),pt=Math.min(pt,(Re.start+Re.count)*qe)),Ie!==null?(We=Math.max(We,0),pt=Math.min(pt,Ie.count)):dt!=null&&(We=Math.max(We,0),pt=Math.min(pt,dt.count));const tn=pt-We;if(tn<0||tn===1/0)return;ve.setup(ce,le,Ce,fe,Ie);let Nt,Ut=te;if(Ie!==null&&(Nt=y.get(Ie),Ut=ye,Ut.setIndex(Nt)),ce.isMesh)le.wireframe===!0?(we.setLineWidth(le.wireframeLinewidth*qt()),Ut.setMode(W.LINES)):Ut.setMode(W.TRIANGLES);else if(ce.isLine){let bn=le.linewidth;bn===void 0&&(bn=1),we.setLineWidth(bn*qt()),ce.isLineSegments?Ut.setMode(W.LINES):ce.isLineLoop?Ut.setMode(W.LINE_LOOP):Ut.setMode(W.LINE_STRIP)}else ce.isPoints?Ut.setMode(W.POINTS):ce.isSprite&&Ut.setMode(W.TRIANGLES);if(ce.isBatchedMesh)if(Ke.get("WEBGL_multi_draw"))Ut.renderMultiDraw(ce._multiDrawStarts,ce._multiDrawCounts,ce._multiDrawCount);else{const bn=ce._multiDrawStarts,He=ce._multiDrawCounts,gn=ce._multiDrawCount,gt=Ie?y.get(Ie).bytesPerElement:1,fr=Ne.get(le).currentProgram.getUniforms();for(let _n=0;_n<gn;_n++)fr.setValue(W,"_gl_DrawID",_n),Ut.render(bn[_n]/gt,He[_n])}else if(ce.isInstancedMesh)Ut.renderInstances(We,tn,ce.count);else if(fe.isInstancedBufferGeometry){const bn=fe._maxInstanceCount!==void 0?fe._maxInstanceCount:1/0,He=Math.min(fe.instanceCount,bn);Ut.renderInstances(We,tn,He)}else Ut.render(We,tn)};function To(L,j,fe,le){V!==null&&L.isNodeMaterial&&V.setObject(le,L),Rt===!0&&Y.setState(L,fe,!1),L.transparent===!0&&L.side===nr&&L.forceSinglePass===!1?(L.side=ci,L.needsUpdate=!0,Vi(L,j,le),L.side=Ss,L.needsUpdate=!0,Vi(L,j,le),L.side=nr):Vi(L,j,le)}this.compile=function(L,j,fe=null){fe===null&&(fe=L),V!==null&&V.renderStart(L,j,fe),A=G.get(fe),A.init(j),T.push(A),fe.traverseVisible(function(ce){ce.isLight&&ce.layers.test(j.layers)&&(A.pushLight(ce),ce.castShadow&&A.pushShadow(ce))}),L!==fe&&L.traverseVisible(function(ce){ce.isLight&&ce.layers.test(j.layers)&&(A.pushLight(ce),ce.castShadow&&A.pushShadow(ce))}),A.setupLights(),V!==null&&V.updateLights(A.state.lightsArray),It=this.localClippingEnabled,Rt=Y.init(this.clippingPlanes,It),Rt===!0&&Y.setGlobalState(this.clippingPlanes,j),V!==null&&oe.render(A.state.shadowsArray,fe,j);const le=new Set;return L.traverse(function(ce){if(!(ce.isMesh||ce.isPoints||ce.isLine||ce.isSprite))return;const Re=ce.material;if(Re)if(Array.isArray(Re))for(let Le=0;Le<Re.length;Le++){const Ce=Re[Le];To(Ce,fe,j,ce),le.add(Ce)}else To(Re,fe,j,ce),le.add(Re)}),A=T.pop(),V!==null&&V.renderEnd(),le},this.compileAsync=function(L,j,fe=null){const le=this.compile(L,j,fe);return new Promise(ce=>{function Re(){if(le.forEach(function(Le){const Ie=Ne.get(Le).currentProgram;(Ie===void 0||Ie.isReady())&&le.delete(Le)}),le.size===0){ce(L);return}setTimeout(Re,10)}Ke.get("KHR_parallel_shader_compile")!==null?Re():setTimeout(Re,10)})};let ws=null;function yc(L){ws&&ws(L)}function Ea(){ur.stop()}function Gi(){ur.start()}const ur=new b0;ur.setAnimationLoop(yc),typeof self<"u"&&ur.setContext(self),this.setAnimationLoop=function(L){ws=L,Se.setAnimationLoop(L),L===null?ur.stop():ur.start()},Se.addEventListener("sessionstart",Ea),Se.addEventListener("sessionend",Gi),this.render=function(L,j){if(j!==void 0&&j.isCamera!==!0){wt("WebGLRenderer.render: camera is not an instance of THREE.Camera.");return}if(F===!0)return;V!==null&&V.renderStart(L,j);const fe=Se.enabled===!0&&Se.isPresenting===!0,le=O!==null&&(se===null||fe)&&O.begin(D,se);if(L.matrixWorldAutoUpdate===!0&&L.updateMatrixWorld(),j.parent===null&&j.matrixWorldAutoUpdate===!0&&j.updateMatrixWorld(),Se.enabled===!0&&Se.isPresenting===!0&&(O===null||O.isCompositing()===!1)&&(Se.cameraAutoUpdate===!0&&Se.updateCamera(j),j=Se.getCamera()),L.isScene===!0&&L.onBeforeRender(D,L,j,se),A=G.get(L,T.length),A.init(j),A.state.textureUnits=Ye.getTextureUnits(),T.push(A),bt.multiplyMatrices(j.projectionMatrix,j.matrixWorldInverse),j.isArrayCamera?At.setFromArrayCamera(j):Ze.setFromProjectionMatrix(bt,Hi,j.reversedDepth),It=this.localClippingEnabled,Rt=Y.init(this.clippingPlanes,It),C=K.get(L,m.length),C.init(),m.push(C),this.info.render.frame++,Se.enabled===!0&&Se.isPresenting===!0){const Le=D.xr.getDepthSensingMesh();Le!==null&&hr(Le,j,-1/0,D.sortObjects)}hr(L,j,0,D.sortObjects),C.finish(),V!==null&&V.updateLights(A.state.lightsArray),D.sortObjects===!0&&C.sort(ke,et),Bt=Se.enabled===!1||Se.isPresenting===!1||Se.hasDepthSensing()===!1,Bt&&I.addToRenderList(C,L),this.info.autoReset===!0&&this.info.reset(),Rt===!0&&Y.beginShadows();const ce=A.state.shadowsArray;if(oe.render(ce,L,j),Rt===!0&&Y.endShadows(),(le&&O.hasRenderPass())===!1){const Le=C.opaque,Ce=C.transmissive;if(A.setupLights(),j.isArrayCamera){const Ie=j.cameras;if(Ce.length>0)for(let qe=0,it=Ie.length;qe<it;qe++){const dt=Ie[qe];Pi(Le,Ce,L,dt)}Bt&&I.render(L);for(let qe=0,it=Ie.length;qe<it;qe++){const dt=Ie[qe];Ao(C,L,dt,dt.viewport)}}else Ce.length>0&&Pi(Le,Ce,L,j),Bt&&I.render(L),Ao(C,L,j)}se!==null&&$===0&&(Ye.updateMultisampleRenderTarget(se),Ye.updateRenderTargetMipmap(se)),le&&O.end(D),L.isScene===!0&&L.onAfterRender(D,L,j),ve.resetDefaultState(),ne=-1,Z=null,T.pop(),T.length>0?(A=T[T.length-1],Ye.setTextureUnits(A.state.textureUnits),Rt===!0&&Y.setGlobalState(D.clippingPlanes,A.state.camera)):A=null,m.pop(),m.length>0?C=m[m.length-1]:C=null,V!==null&&V.renderEnd()};function hr(L,j,fe,le){if(L.visible===!1)return;if(L.layers.test(j.layers)){if(L.isGroup)fe=L.renderOrder;else if(L.isLOD)L.autoUpdate===!0&&L.update(j);else if(L.isLight)A.pushLight(L),L.castShadow&&A.pushShadow(L);else if(L.isSprite){const Le=j.isArrayCamera?At:Ze;if(!L.frustumCulled||L.intersectsFrustum(Le)){le&&ft.setFromMatrixPosition(L.matrixWorld).applyMatrix4(bt);const Ce=N.update(L),Ie=L.material;Ie.visible&&C.push(L,Ce,Ie,fe,ft.z,null,j)}}else if(L.isMesh||L.isLine||L.isPoints){const Le=j.isArrayCamera?At:Ze;if(!L.frustumCulled||L.intersectsFrustum(Le)){const Ce=N.update(L),Ie=L.material;if(le&&(L.boundingSphere!==void 0?(L.boundingSphere===null&&L.computeBoundingSphere(),ft.copy(L.boundingSphere.center)):(Ce.boundingSphere===null&&Ce.computeBoundingSphere(),ft.copy(Ce.boundingSphere.center)),ft.applyMatrix4(L.matrixWorld).applyMatrix4(bt)),Array.isArray(Ie)){const qe=Ce.groups;for(let it=0,dt=qe.length;it<dt;it++){const We=qe[it],pt=Ie[We.materialIndex];pt&&pt.visible&&C.push(L,Ce,pt,fe,ft.z,We,j)}}else Ie.visible&&C.push(L,Ce,Ie,fe,ft.z,null,j)}}}const Re=L.children;for(let Le=0,Ce=Re.length;Le<Ce;Le++)hr(Re[Le],j,fe,le)}function Ao(L,j,fe,le){const{opaque:ce,transmissive:Re,transparent:Le}=L;A.setupLightsView(fe),Rt===!0&&Y.setGlobalState(D.clippingPlanes,fe),le&&we.viewport(ie.copy(le)),ce.length>0&&sn(ce,j,fe),Re.length>0&&sn(Re,j,fe),Le.length>0&&sn(Le,j,fe),we.buffers.depth.setTest(!0),we.buffers.depth.setMask(!0),we.buffers.color.setMask(!0),we.setPolygonOffset(!1)}function Pi(L,j,fe,le){if((fe.isScene===!0?fe.overrideMaterial:null)!==null)return;if(A.state.transmissionRenderTarget[le.id]===void 0){const We=Ke.has("EXT_color_buffer_half_float")||Ke.has("EXT_color_buffer_float");A.state.transmissionRenderTarget[le.id]=new sr(1,1,{generateMipmaps:!0,type:We?lr:vi,minFilter:Yr,samples:Math.max(4,je.samples),stencilBuffer:s,resolveDepthBuffer:!1,resolveStencilBuffer:!1,storeMultisampledDepthBuffer:!1,storeMultisampledStencilBuffer:!1,colorSpace:xt.workingColorSpace})}const Re=A.state.transmissionRenderTarget[le.id],Le=le.viewport||ie;Re.setSize(Le.z*D.transmissionResolutionScale,Le.w*D.transmissionResolutionScale);const Ce=D.getRenderTarget(),Ie=D.getActiveCubeFace(),qe=D.getActiveMipmapLevel();D.setRenderTarget(Re),D.getClearColor(ae),_e=D.getClearAlpha(),_e<1&&D.setClearColor(16777215,.5),D.clear(),Bt&&I.render(fe);const it=D.toneMapping;D.toneMapping=wr;const dt=le.viewport;if(le.viewport!==void 0&&(le.viewport=void 0),A.setupLightsView(le),Rt===!0&&Y.setGlobalState(D.clippingPlanes,le),sn(L,fe,le),Ye.updateMultisampleRenderTarget(Re),Ye.updateRenderTargetMipmap(Re),Ke.has("WEBGL_multisampled_render_to_texture")===!1){let We=!1;for(let pt=0,tn=j.length;pt<tn;pt++){const Nt=j[pt],{object:Ut,geometry:bn,material:He,group:gn}=Nt;if(He.side===nr&&Ut.layers.test(le.layers)){const gt=He.side;He.side=ci,He.needsUpdate=!0,dn(Ut,fe,le,bn,He,gn),He.side=gt,He.needsUpdate=!0,We=!0}}We===!0&&(Ye.updateMultisampleRenderTarget(Re),Ye.updateRenderTargetMipmap(Re))}D.setRenderTarget(Ce,Ie,qe),D.setClearColor(ae,_e),dt!==void 0&&(le.viewport=dt),D.toneMapping=it}function sn(L,j,fe){const le=j.isScene===!0?j.overrideMaterial:null;for(let ce=0,Re=L.length;ce<Re;ce++){const Le=L[ce],{object:Ce,geometry:Ie,group:qe}=Le;let it=Le.material;it.allowOverride===!0&&le!==null&&(it=le),Ce.layers.test(fe.layers)&&dn(Ce,j,fe,Ie,it,qe)}}function dn(L,j,fe,le,ce,Re){V!==null&&ce.isNodeMaterial&&V.setObject(L,ce),L.onBeforeRender(D,j,fe,le,ce,Re),L.modelViewMatrix.multiplyMatrices(fe.matrixWorldInverse,L.matrixWorld),L.normalMatrix.getNormalMatrix(L.modelViewMatrix),ce.onBeforeRender(D,j,fe,le,L,Re),ce.transparent===!0&&ce.side===nr&&ce.forceSinglePass===!1?(ce.side=ci,ce.needsUpdate=!0,D.renderBufferDirect(fe,j,le,ce,L,Re),ce.side=Ss,ce.needsUpdate=!0,D.renderBufferDirect(fe,j,le,ce,L,Re),ce.side=nr):D.renderBufferDirect(fe,j,le,ce,L,Re),L.onAfterRender(D,j,fe,le,ce,Re)}function pn(L){let j=0;for(const fe of L)fe.texture!==null&&j++;return j}function Vi(L,j,fe){j.isScene!==!0&&(j=Xt);const le=Ne.get(L),ce=A.state.lights,Re=A.state.shadowsArray,Le=ce.state.version,Ce=U.getParameters(L,ce.state,Re,j,fe,A.state.lightProbeGridArray),Ie=U.getProgramCacheKey(Ce);let qe=le.programs;le.environment=L.isMeshStandardMaterial||L.isMeshLambertMaterial||L.isMeshPhongMaterial?j.environment:null,le.fog=j.fog;const it=L.isMeshStandardMaterial||L.isMeshLambertMaterial&&!L.envMap||L.isMeshPhongMaterial&&!L.envMap;le.envMap=u.get(L.envMap||le.environment,it),le.envMapRotation=le.environment!==null&&L.envMap===null?j.environmentRotation:L.envMapRotation,qe===void 0&&(L.addEventListener("dispose",lt),qe=new Map,le.programs=qe,le.programVariants=new Map);let dt=qe.get(Ie);if(dt!==void 0){if(le.currentProgram===dt&&le.lightsStateVersion===Le)return Ro(L,Ce),dt}else Ce.uniforms=U.getUniforms(L),V!==null&&L.isNodeMaterial&&V.build(L,fe,Ce),L.onBeforeCompile(Ce,D),dt=U.acquireProgram(Ce,Ie),qe.set(Ie,dt),le.uniforms=Ce.uniforms;const We=le.uniforms;return(!L.isShaderMaterial&&!L.isRawShaderMaterial||L.clipping===!0)&&(We.clippingPlanes=Y.uniform),Ro(L,Ce),le.needsLights=Pr(L),le.lightsStateVersion=Le,le.needsLights&&(We.ambientLightColor.value=ce.state.ambient,We.lightProbe.value=ce.state.probe,We.sunLights.value=ce.state.sun,We.sunLightShadows.value=ce.state.sunShadow,We.directionalLights.value=ce.state.directional,We.directionalLightShadows.value=ce.state.directionalShadow,We.spotLights.value=ce.state.spot,We.spotLightShadows.value=ce.state.spotShadow,We.rectAreaLights.value=ce.state.rectArea,We.ltc_1.value=ce.state.rectAreaLTC1,We.ltc_2.value=ce.state.rectAreaLTC2,We.pointLights.value=ce.state.point,We.pointLightShadows.value=ce.state.pointShadow,We.hemisphereLights.value=ce.state.hemi,We.sunShadowMatrix.value=ce.state.sunShadowMatrix,We.sunShadowCascade.value=ce.state.sunShadowCascade,We.directionalShadowMatrix.value=ce.state.directionalShadowMatrix,We.spotLightMatrix.value=ce.state.spotLightMatrix,We.spotLightMap.value=ce.state.spotLightMap,We.pointShadowMatrix.value=ce.state.pointShadowMatrix),le.numLightProbeGrids=pn(A.state.lightProbeGridArray),le.currentProgram=dt,le.uniformsList=null,dt}function ui(L,j,fe,le,ce){const Re=Ne.get(L),Le=Re.currentProgram.id+","+le+","+ce;let Ce=Re.programVariants.get(Le);return Ce===void 0?(Ce=Vi(L,j,fe),Re.programVariants.set(Le,Ce)):(Re.currentProgram=Ce,Re.uniformsList=null,Re.outputColorSpace=le,Re.toneMapping=ce),Ce}function Cr(L){if(L.uniformsList===null){const j=L.currentProgram.getUniforms();L.uniformsList=Nl.seqWithValue(j.seq,L.uniforms)}return L.uniformsList}function Ro(L,j){const fe=Ne.get(L);fe.outputColorSpace=j.outputColorSpace,fe.batching=j.batching,fe.batchingColor=j.batchingColor,fe.instancing=j.instancing,fe.instancingColor=j.instancingColor,fe.instancingMorph=j.instancingMorph,fe.skinning=j.skinning,fe.morphTargets=j.morphTargets,fe.morphNormals=j.morphNormals,fe.morphColors=j.morphColors,fe.morphTargetsCount=j.morphTargetsCount,fe.numClippingPlanes=j.numClippingPlanes,fe.numIntersection=j.numClipIntersection,fe.vertexAlphas=j.vertexAlphas,fe.vertexTangents=j.vertexTangents,fe.toneMapping=j.toneMapping}function Co(L,j,fe,le,ce){j.isScene!==!0&&(j=Xt),Ye.resetTextureUnits();const Re=j.fog,Le=le.isMeshStandardMaterial||le.isMeshLambertMaterial||le.isMeshPhongMaterial?j.environment:null,Ce=se===null?D.outputColorSpace:se.isXRRenderTarget===!0?se.texture.colorSpace:xt.workingColorSpace,Ie=le.isMeshStandardMaterial||le.isMeshLambertMaterial&&!le.envMap||le.isMeshPhongMaterial&&!le.envMap,qe=u.get(le.envMap||Le,Ie),it=le.vertexColors===!0&&!!fe.attributes.color&&fe.attributes.color.itemSize===4,dt=!!fe.attributes.tangent&&(!!le.normalMap||le.anisotropy>0),We=!!fe.morphAttributes.position,pt=!!fe.morphAttributes.normal,tn=!!fe.morphAttributes.color;let Nt=wr;le.toneMapped&&(se===null||se.isXRRenderTarget===!0)&&(Nt=D.toneMapping);const Ut=fe.morphAttributes.position||fe.morphAttributes.normal||fe.morphAttributes.color,bn=Ut!==void 0?Ut.length:0,He=Ne.get(le),gn=A.state.lights;if(Rt===!0&&(It===!0||L!==Z)){const Ft=L===Z&&le.id===ne;Y.setState(le,L,Ft)}let gt=!1,fr=!1;le.version===He.__version?He.needsLights&&He.lightsStateVersion!==gn.state.version||ce.isBatchedMesh&&He.batching===!1||!ce.isBatchedMesh&&He.batching===!0||ce.isBatchedMesh&&He.batchingColor===!0&&ce._colorsTexture===null||ce.isBatchedMesh&&He.batchingColor===!1&&ce._colorsTexture!==null||ce.isInstancedMesh&&He.instancing===!1||!ce.isInstancedMesh&&He.instancing===!0||ce.isSkinnedMesh&&He.skinning===!1||!ce.isSkinnedMesh&&He.skinning===!0||ce.isInstancedMesh&&He.instancingColor===!0&&ce.instanceColor===null||ce.isInstancedMesh&&He.instancingColor===!1&&ce.instanceColor!==null||ce.isInstancedMesh&&He.instancingMorph===!0&&ce.morphTexture===null||ce.isInstancedMesh&&He.instancingMorph===!1&&ce.morphTexture!==null||He.envMap!==qe||le.fog===!0&&He.fog!==Re||He.numClippingPlanes!==void 0&&(He.numClippingPlanes!==Y.numPlanes||He.numIntersection!==Y.numIntersection)||He.vertexAlphas!==it||He.vertexTangents!==dt||He.morphTargets!==We||He.morphNormals!==pt||He.morphColors!==tn||He.morphTargetsCount!==bn||He.numLightProbeGrids!==pn(A.state.lightProbeGridArray)?gt=!0:(He.outputColorSpace!==Ce||He.toneMapping!==Nt)&&(fr=!0):(gt=!0,He.__version=le.version);let _n=He.currentProgram;(gt===!0||fr===!0)&&(_n=fr===!0?ui(le,j,ce,Ce,Nt):Vi(le,j,ce),V&&le.isNodeMaterial&&V.onUpdateProgram(le,_n,He));let Rs=!1,Wi=!1,dr=!1;const ct=_n.getUniforms(),on=He.uniforms;if(we.useProgram(_n.program)&&(Rs=!0,Wi=!0,dr=!0),le.id!==ne&&(ne=le.id,Wi=!0),Rs||Z!==L){we.buffers.depth.getReversed()&&L.reversedDepth!==!0&&(L._reversedDepth=!0,L.updateProjectionMatrix()),ct.setValue(W,"projectionMatrix",L.projectionMatrix),ct.setValue(W,"viewMatrix",L.matrixWorldInverse);const vn=ct.map.cameraPosition;vn!==void 0&&vn.setValue(W,rn.setFromMatrixPosition(L.matrixWorld)),je.logarithmicDepthBuffer&&ct.setValue(W,"logDepthBufFC",2/(Math.log(L.far+1)/Math.LN2)),(le.isMeshPhongMaterial||le.isMeshToonMaterial||le.isMeshLambertMaterial||le.isMeshBasicMaterial||le.isMeshStandardMaterial||le.isShaderMaterial)&&ct.setValue(W,"isOrthographic",L.isOrthographicCamera===!0),Z!==L&&(Z=L,Wi=!0,dr=!0)}if(He.needsLights&&(gn.state.sunShadowMap.length>0&&ct.setValue(W,"sunShadowMap",gn.state.sunShadowMap,Ye),gn.state.directionalShadowMap.length>0&&ct.setValue(W,"directionalShadowMap",gn.state.directionalShadowMap,Ye),gn.state.spotShadowMap.length>0&&ct.setValue(W,"spotShadowMap",gn.state.spotShadowMap,Ye),gn.state.pointShadowMap.length>0&&ct.setValue(W,"pointShadowMap",gn.state.pointShadowMap,Ye)),ce.isSkinnedMesh){ct.setOptional(W,ce,"bindMatrix"),ct.setOptional(W,ce,"bindMatrixInverse");const Ft=ce.skeleton;Ft&&(Ft.boneTexture===null&&Ft.computeBoneTexture(),ct.setValue(W,"boneTexture",Ft.boneTexture,Ye))}ce.isBatchedMesh&&(ct.setOptional(W,ce,"batchingTexture"),ct.setValue(W,"batchingTexture",ce._matricesTexture,Ye),ct.setOptional(W,ce,"batchingIdTexture"),ct.setValue(W,"batchingIdTexture",ce._indirectTexture,Ye),ct.setOptional(W,ce,"batchingColorTexture"),ce._colorsTexture!==null&&ct.setValue(W,"batchingColorTexture",ce._colorsTexture,Ye));const Kn=fe.morphAttributes;if((Kn.position!==void 0||Kn.normal!==void 0||Kn.color!==void 0)&&Q.update(ce,fe,_n),(Wi||He.receiveShadow!==ce.receiveShadow)&&(He.receiveShadow=ce.receiveShadow,ct.setValue(W,"receiveShadow",ce.receiveShadow)),(le.isMeshStandardMaterial||le.isMeshLambertMaterial||le.isMeshPhongMaterial)&&le.envMap===null&&j.environment!==null&&(on.envMapIntensity.value=j.environmentIntensity),on.dfgLUT!==void 0&&(on.dfgLUT.value=xT()),Wi){if(ct.setValue(W,"toneMappingExposure",D.toneMappingExposure),He.needsLights&&Ts(on,dr),Re&&le.fog===!0&&z.refreshFogUniforms(on,Re),z.refreshMaterialUniforms(on,le,Me,me,A.state.transmissionRenderTarget[L.id]),He.needsLights&&He.numLightProbeGrids>0){const Ft=E;let vn=0;for(const Gn of A.state.lightProbeGridArray)Gn.texture!==null&&(Ft.textures[vn]=Gn.texture,Ft.min[vn]=Gn.boundingBox.min,Ft.max[vn]=Gn.boundingBox.max,Ft.resolution[vn]=Gn.resolution,vn++);for(const Gn in Ft)Ft[Gn].length=vn;on.probesSH.value=Ft.textures,on.probesMin.value=Ft.min,on.probesMax.value=Ft.max,on.probesResolution.value=Ft.resolution}Nl.upload(W,Cr(He),on,Ye)}if(le.isShaderMaterial&&le.uniformsNeedUpdate===!0&&(Nl.upload(W,Cr(He),on,Ye),le.uniformsNeedUpdate=!1),le.isSpriteMaterial&&ct.setValue(W,"center",ce.center),ct.setValue(W,"modelViewMatrix",ce.modelViewMatrix),ct.setValue(W,"normalMatrix",ce.normalMatrix),ct.setValue(W,"modelMatrix",ce.matrixWorld),le.uniformsGroups!==void 0){const Ft=le.uniformsGroups;for(let vn=0,Gn=Ft.length;vn<Gn;vn++){const wa=Ft[vn];Ee.update(wa,_n),Ee.bind(wa,_n)}}return _n}function Ts(L,j){L.ambientLightColor.needsUpdate=j,L.lightProbe.needsUpdate=j,L.sunLights.needsUpdate=j,L.sunLightShadows.needsUpdate=j,L.directionalLights.needsUpdate=j,L.directionalLightShadows.needsUpdate=j,L.pointLights.needsUpdate=j,L.pointLightShadows.needsUpdate=j,L.spotLights.needsUpdate=j,L.spotLightShadows.needsUpdate=j,L.rectAreaLights.needsUpdate=j,L.hemisphereLights.needsUpdate=j}function Pr(L){return L.isMeshLambertMaterial||L.isMeshToonMaterial||L.isMeshPhongMaterial||L.isMeshStandardMaterial||L.isShadowMaterial||L.isShaderMaterial&&L.lights===!0}this.getActiveCubeFace=function(){return re},this.getActiveMipmapLevel=function(){return $},this.getRenderTarget=function(){return se},this.setRenderTargetTextures=function(L,j,fe){const le=Ne.get(L);le.__autoAllocateDepthBuffer=L.resolveDepthBuffer===!1,le.__autoAllocateDepthBuffer===!1&&(le.__useRenderToTexture=!1),Ne.get(L.texture).__webglTexture=j,Ne.get(L.depthTexture).__webglTexture=le.__autoAllocateDepthBuffer?void 0:fe,le.__hasExternalTextures=!0},this.setRenderTargetFramebuffer=function(L,j){const fe=Ne.get(L);fe.__webglFramebuffer=j,fe.__useDefaultFramebuffer=j===void 0},this.setRenderTarget=function(L,j=0,fe=0){se=L,re=j,$=fe;let le=null,ce=!1,Re=!1;if(L){const Ce=Ne.get(L);if(Ce.__useDefaultFramebuffer!==void 0){we.bindFramebuffer(W.FRAMEBUFFER,Ce.__webglFramebuffer),ie.copy(L.viewport),de.copy(L.scissor),he=L.scissorTest,we.viewport(ie),we.scissor(de),we.setScissorTest(he),ne=-1;return}else if(Ce.__webglFramebuffer===void 0)Ye.setupRenderTarget(L);else if(Ce.__hasExternalTextures)Ye.rebindTextures(L,Ne.get(L.texture).__webglTexture,Ne.get(L.depthTexture).__webglTexture);else if(L.depthBuffer){const it=L.depthTexture;if(Ce.__boundDepthTexture!==it){if(it!==null&&Ne.has(it)&&(L.width!==it.image.width||L.height!==it.image.height))throw new Error("THREE.WebGLRenderer: Attached DepthTexture is initialized to the incorrect size.");Ye.setupDepthRenderbuffer(L)}}const Ie=L.texture;(Ie.isData3DTexture||Ie.isDataArrayTexture||Ie.isCompressedArrayTexture)&&(Re=!0);const qe=Ne.get(L).__webglFramebuffer;L.isWebGLCubeRenderTarget?(Array.isArray(qe[j])?le=qe[j][fe]:le=qe[j],ce=!0):L.samples>0&&Ye.useMultisampledRTT(L)===!1?le=Ne.get(L).__webglMultisampledFramebuffer:Array.isArray(qe)?le=qe[fe]:le=qe,ie.copy(L.viewport),de.copy(L.scissor),he=L.scissorTest}else ie.copy(Fe).multiplyScalar(Me).floor(),de.copy(rt).multiplyScalar(Me).floor(),he=Xe;if(fe!==0&&(le=J),we.bindFramebuffer(W.FRAMEBUFFER,le)&&we.drawBuffers(L,le),we.viewport(ie),we.scissor(de),we.setScissorTest(he),ce){const Ce=Ne.get(L.texture);W.framebufferTexture2D(W.FRAMEBUFFER,W.COLOR_ATTACHMENT0,W.TEXTURE_CUBE_MAP_POSITIVE_X+j,Ce.__webglTexture,fe)}else if(Re){const Ce=j;for(let Ie=0;Ie<L.textures.length;Ie++){const qe=Ne.get(L.textures[Ie]);W.framebufferTextureLayer(W.FRAMEBUFFER,W.COLOR_ATTACHMENT0+Ie,qe.__webglTexture,fe,Ce)}}else if(L!==null&&fe!==0){const Ce=Ne.get(L.texture);W.framebufferTexture2D(W.FRAMEBUFFER,W.COLOR_ATTACHMENT0,W.TEXTURE_2D,Ce.__webglTexture,fe)}ne=-1};function As(L){const j=Ne.get(L);return(j.__readFormat!==L.format||j.__readType!==L.type)&&(j.__readFormat=L.format,j.__readType=L.type,j.__formatReadable=je.textureFormatReadable(L.format),j.__typeReadable=je.textureTypeReadable(L.type)),j}this.readRenderTargetPixels=function(L,j,fe,le,ce,Re,Le,Ce=0){if(!(L&&L.isWebGLRenderTarget)){wt("WebGLRenderer.readRenderTargetPixels: renderTarget is not THREE.WebGLRenderTarget.");return}let Ie=Ne.get(L).__webglFramebuffer;if(L.isWebGLCubeRenderTarget&&Le!==void 0&&(Ie=Ie[Le],Array.isArray(Ie)&&(Ie=Ie[0])),Ie){we.bindFramebuffer(W.FRAMEBUFFER,Ie);try{const qe=L.textures[Ce],it=qe.format,dt=qe.type;L.textures.length>1&&W.readBuffer(W.COLOR_ATTACHMENT0+Ce);const We=As(qe);if(We.__formatReadable===!1){wt("WebGLRenderer.readRenderTargetPixels: renderTarget is not in RGBA or implementation defined format.");return}if(We.__typeReadable===!1){wt("WebGLRenderer.readRenderTargetPixels: renderTarget is not in UnsignedByteType or implementation defined type.");return}j>=0&&j<=L.width-le&&fe>=0&&fe<=L.height-ce&&W.readPixels(j,fe,le,ce,pe.convert(it),pe.convert(dt),Re)}finally{const qe=se!==null?Ne.get(se).__webglFramebuffer:null;we.bindFramebuffer(W.FRAMEBUFFER,qe)}}},this.readRenderTargetPixelsAsync=async function(L,j,fe,le,ce,Re,Le,Ce=0){if(!(L&&L.isWebGLRenderTarget))throw new Error("THREE.WebGLRenderer.readRenderTargetPixels: renderTarget is not THREE.WebGLRenderTarget.");let Ie=Ne.get(L).__webglFramebuffer;if(L.isWebGLCubeRenderTarget&&Le!==void 0&&(Ie=Ie[Le],Array.isArray(Ie)&&(Ie=Ie[0])),Ie)if(j>=0&&j<=L.width-le&&fe>=0&&fe<=L.height-ce){we.bindFramebuffer(W.FRAMEBUFFER,Ie);const qe=L.textures[Ce],it=qe.format,dt=qe.type;L.textures.length>1&&W.readBuffer(W.COLOR_ATTACHMENT0+Ce);const We=As(qe);if(We.__formatReadable===!1)throw new Error("THREE.WebGLRenderer.readRenderTargetPixelsAsync: renderTarget is not in RGBA or implementation defined format.");if(We.__typeReadable===!1)throw new Error("THREE.WebGLRenderer.readRenderTargetPixelsAsync: renderTarget is not in UnsignedByteType or implementation defined type.");const pt=W.createBuffer();W.bindBuffer(W.PIXEL_PACK_BUFFER,pt),W.bufferData(W.PIXEL_PACK_BUFFER,Re.byteLength,W.STREAM_READ),W.readPixels(j,fe,le,ce,pe.convert(it),pe.convert(dt),0),W.bindBuffer(W.PIXEL_PACK_BUFFER,null);const tn=se!==null?Ne.get(se).__webglFramebuffer:null;we.bindFramebuffer(W.FRAMEBUFFER,tn);const Nt=W.fenceSync(W.SYNC_GPU_COMMANDS_COMPLETE,0);return W.flush(),await MS(W,Nt,4),W.bindBuffer(W.PIXEL_PACK_BUFFER,pt),W.getBufferSubData(W.PIXEL_PACK_BUFFER,0,Re),W.bindBuffer(W.PIXEL_PACK_BUFFER,null),W.deleteBuffer(pt),W.deleteSync(Nt),Re}else throw new Error("THREE.WebGLRenderer.readRenderTargetPixelsAsync: requested read bounds are out of range.")},this.copyFramebufferToTexture=function(L,j=null,fe=0){const le=Math.pow(2,-fe),ce=Math.floor(L.image.width*le),Re=Math.floor(L.image.height*le),Le=j!==null?j.x:0,Ce=j!==null?j.y:0;Ye.setTexture2D(L,0),W.copyTexSubImage2D(W.TEXTURE_2D,fe,0,0,Le,Ce,ce,Re),we.unbindTexture()},this.copyTextureToTexture=function(L,j,fe=null,le=null,ce=0,Re=0){let Le,Ce,Ie,qe,it,dt,We,pt,tn;const Nt=L.isCompressedTexture?L.mipmaps[Re]:L.image;if(fe!==null)Le=fe.max.x-fe.min.x,Ce=fe.max.y-fe.min.y,Ie=fe.isBox3?fe.max.z-fe.min.z:1,qe=fe.min.x,it=fe.min.y,dt=fe.isBox3?fe.min.z:0;else{const ct=Math.pow(2,-ce);Le=Math.floor(Nt.width*ct),Ce=Math.floor(Nt.height*ct),L.isDataArrayTexture?Ie=Nt.depth:L.isData3DTexture?Ie=Math.floor(Nt.depth*ct):Ie=1,qe=0,it=0,dt=0}le!==null?(We=le.x,pt=le.y,tn=le.z):(We=0,pt=0,tn=0);const Ut=pe.convert(j.format),bn=pe.convert(j.type);let He;j.isData3DTexture?(Ye.setTexture3D(j,0),He=W.TEXTURE_3D):j.isDataArrayTexture||j.isCompressedArrayTexture?(Ye.setTexture2DArray(j,0),He=W.TEXTURE_2D_ARRAY):(Ye.setTexture2D(j,0),He=W.TEXTURE_2D),we.activeTexture(W.TEXTURE0),we.pixelStorei(W.UNPACK_FLIP_Y_WEBGL,j.flipY),we.pixelStorei(W.UNPACK_PREMULTIPLY_ALPHA_WEBGL,j.premultiplyAlpha),we.pixelStorei(W.UNPACK_ALIGNMENT,j.unpackAlignment);const gn=we.getParameter(W.UNPACK_ROW_LENGTH),gt=we.getParameter(W.UNPACK_IMAGE_HEIGHT),fr=we.getParameter(W.UNPACK_SKIP_PIXELS),_n=we.getParameter(W.UNPACK_SKIP_ROWS),Rs=we.getParameter(W.UNPACK_SKIP_IMAGES);we.pixelStorei(W.UNPACK_ROW_LENGTH,Nt.width),we.pixelStorei(W.UNPACK_IMAGE_HEIGHT,Nt.height),we.pixelStorei(W.UNPACK_SKIP_PIXELS,qe),we.pixelStorei(W.UNPACK_SKIP_ROWS,it),we.pixelStorei(W.UNPACK_SKIP_IMAGES,dt);const Wi=L.isDataArrayTexture||L.isData3DTexture,dr=j.isDataArrayTexture||j.isData3DTexture;if(L.isDepthTexture){const ct=Ne.get(L),on=Ne.get(j),Kn=Ne.get(ct.__renderTarget),Ft=Ne.get(on.__renderTarget);we.bindFramebuffer(W.READ_FRAMEBUFFER,Kn.__webglFramebuffer),we.bindFramebuffer(W.DRAW_FRAMEBUFFER,Ft.__webglFramebuffer);for(let vn=0;vn<Ie;vn++)Wi&&(W.framebufferTextureLayer(W.READ_FRAMEBUFFER,W.COLOR_ATTACHMENT0,Ne.get(L).__webglTexture,ce,dt+vn),W.framebufferTextureLayer(W.DRAW_FRAMEBUFFER,W.COLOR_ATTACHMENT0,Ne.get(j).__webglTexture,Re,tn+vn)),W.blitFramebuffer(qe,it,qe+Le,it+Ce,We,pt,We+Le,pt+Ce,W.DEPTH_BUFFER_BIT,W.NEAREST);we.bindFramebuffer(W.READ_FRAMEBUFFER,null),we.bindFramebuffer(W.DRAW_FRAMEBUFFER,null)}else if(ce!==0||L.isRenderTargetTexture||Ne.has(L)){const ct=Ne.get(L),on=Ne.get(j);we.bindFramebuffer(W.READ_FRAMEBUFFER,k),we.bindFramebuffer(W.DRAW_FRAMEBUFFER,q);for(let Kn=0;Kn<Ie;Kn++)Wi?W.framebufferTextureLayer(W.READ_FRAMEBUFFER,W.COLOR_ATTACHMENT0,ct.__webglTexture,ce,dt+Kn):W.framebufferTexture2D(W.READ_FRAMEBUFFER,W.COLOR_ATTACHMENT0,W.TEXTURE_2D,ct.__webglTexture,ce),dr?W.framebufferTextureLayer(W.DRAW_FRAMEBUFFER,W.COLOR_ATTACHMENT0,on.__webglTexture,Re,tn+Kn):W.framebufferTexture2D(W.DRAW_FRAMEBUFFER,W.COLOR_ATTACHMENT0,W.TEXTURE_2D,on.__webglTexture,Re),ce!==0?W.blitFramebuffer(qe,it,qe+Le,it+Ce,We,pt,We+Le,pt+Ce,W.COLOR_BUFFER_BIT,W.NEAREST):dr?W.copyTexSubImage3D(He,Re,We,pt,tn+Kn,qe,it,Le,Ce):W.copyTexSubImage2D(He,Re,We,pt,qe,it,Le,Ce);we.bindFramebuffer(W.READ_FRAMEBUFFER,null),we.bindFramebuffer(W.DRAW_FRAMEBUFFER,null)}else dr?L.isDataTexture||L.isData3DTexture?W.texSubImage3D(He,Re,We,pt,tn,Le,Ce,Ie,Ut,bn,Nt.data):j.isCompressedArrayTexture?W.compressedTexSubImage3D(He,Re,We,pt,tn,Le,Ce,Ie,Ut,Nt.data):W.texSubImage3D(He,Re,We,pt,tn,Le,Ce,Ie,Ut,bn,Nt):L.isDataTexture?W.texSubImage2D(W.TEXTURE_2D,Re,We,pt,Le,Ce,Ut,bn,Nt.data):L.isCompressedTexture?W.compressedTexSubImage2D(W.TEXTURE_2D,Re,We,pt,Nt.width,Nt.height,Ut,Nt.data):W.texSubImage2D(W.TEXTURE_2D,Re,We,pt,Le,Ce,Ut,bn,Nt);we.pixelStorei(W.UNPACK_ROW_LENGTH,gn),we.pixelStorei(W.UNPACK_IMAGE_HEIGHT,gt),we.pixelStorei(W.UNPACK_SKIP_PIXELS,fr),we.pixelStorei(W.UNPACK_SKIP_ROWS,_n),we.pixelStorei(W.UNPACK_SKIP_IMAGES,Rs),Re===0&&j.generateMipmaps===!0&&j.mipmapsAutoUpdate===!0&&W.generateMipmap(He),we.unbindTexture()},this.initRenderTarget=function(L){Ne.get(L).__webglFramebuffer===void 0&&Ye.setupRenderTarget(L)},this.initTexture=function(L){L.isCubeTexture?Ye.setTextureCube(L,0):L.isData3DTexture?Ye.setTexture3D(L,0):L.isDataArrayTexture||L.isCompressedArrayTexture?Ye.setTexture2DArray(L,0):Ye.setTexture2D(L,0),we.unbindTexture()},this.resetState=function(){re=0,$=0,se=null,we.reset(),ve.reset()},typeof __THREE_DEVTOOLS__<"u"&&__THREE_DEVTOOLS__.dispatchEvent(new CustomEvent("observe",{detail:this}))}get coordinateSystem(){return Hi}get outputColorSpace(){return this._outputColorSpace}set outputColorSpace(e){this._outputColorSpace=e;const t=this.getContext();t.drawingBufferColorSpace=xt._getDrawingBufferColorSpace(e),t.unpackColorSpace=xt._getUnpackColorSpace()}}const ng={type:"change"},jf={type:"start"},N0={type:"end"},ml=new Sa,ig=new yr,ST=Math.cos(70*l0.DEG2RAD),En=new X,ri=2*Math.PI,Lt={NONE:-1,ROTATE:0,DOLLY:1,PAN:2,TOUCH_ROTATE:3,TOUCH_PAN:4,TOUCH_DOLLY_PAN:5,TOUCH_DOLLY_ROTATE:6},Yu=1e-6;class MT extends M0{constructor(e,t=null){super(e,t),this.state=Lt.NONE,this.target=new X,this.cursor=new X,this.minDistance=0,this.maxDistance=1/0,this.minZoom=0,this.maxZoom=1/0,this.minTargetRadius=0,this.maxTargetRadius=1/0,this.minPolarAngle=0,this.maxPolarAngle=Math.PI,this.minAzimuthAngle=-1/0,this.maxAzimuthAngle=1/0,this.enableDamping=!1,this.dampingFactor=.05,this.enableZoom=!0,this.zoomSpeed=1,this.enableRotate=!0,this.rotateSpeed=1,this.keyRotateSpeed=1,this.enablePan=!0,this.panSpeed=1,this.screenSpacePanning=!0,this.keyPanSpeed=7,this.zoomToCursor=!1,this.autoRotate=!1,this.autoRotateSpeed=2,this.keys={LEFT:"ArrowLeft",UP:"ArrowUp",RIGHT:"ArrowRight",BOTTOM:"ArrowDown"},this.mouseButtons={LEFT:co.ROTATE,MIDDLE:co.DOLLY,RIGHT:co.PAN},this.touches={ONE:io.ROTATE,TWO:io.DOLLY_PAN},this.target0=this.target.clone(),this.position0=this.object.position.clone(),this.zoom0=this.object.zoom,this._cursorStyle="auto",this._domElementKeyEvents=null,this._lastPosition=new X,this._lastQuaternion=new Fn,this._lastTargetPosition=new X,this._quat=new Fn().setFromUnitVectors(e.up,new X(0,1,0)),this._quatInverse=this._quat.clone().invert(),this._spherical=new Dm,this._sphericalDelta=new Dm,this._scale=1,this._panOffset=new X,this._rotateStart=new nt,this._rotateEnd=new nt,this._rotateDelta=new nt,this._panStart=new nt,this._panEnd=new nt,this._panDelta=new nt,this._dollyStart=new nt,this._dollyEnd=new nt,this._dollyDelta=new nt,this._dollyDirection=new X,this._mouse=new nt,this._performCursorZoom=!1,this._pointers=[],this._pointerPositions={},this._controlActive=!1,this._onPointerMove=ET.bind(this),this._onPointerDown=bT.bind(this),this._onPointerUp=wT.bind(this),this._onContextMenu=DT.bind(this),this._onMouseWheel=RT.bind(this),this._onKeyDown=CT.bind(this),this._onTouchStart=PT.bind(this),this._onTouchMove=LT.bind(this),this._onMouseDown=TT.bind(this),this._onMouseMove=AT.bind(this),this._interceptControlDown=IT.bind(this),this._interceptControlUp=NT.bind(this),this.domElement!==null&&this.connect(this.domElement),this.update()}set cursorStyle(e){this._cursorStyle=e,e==="grab"?this.domElement.style.cursor="grab":this.domElement.style.cursor="auto"}get cursorStyle(){return this._cursorStyle}connect(e){super.connect(e),this.domElement.addEventListener("pointerdown",this._onPointerDown),this.domElement.addEventListener("pointercancel",this._onPointerUp),this.domElement.addEventListener("contextmenu",this._onContextMenu),this.domElement.addEventListener("wheel",this._onMouseWheel,{passive:!1}),this.domElement.ownerDocument.addEventListener("keydown",this._interceptControlDown,{passive:!0,capture:!0}),this.domElement.style.touchAction="none"}disconnect(){this.state=Lt.NONE,this.domElement.removeEventListener("pointerdown",this._onPointerDown),this.domElement.ownerDocument.removeEventListener("pointermove",this._onPointerMove),this.domElement.ownerDocument.removeEventListener("pointerup",this._onPointerUp),this.domElement.removeEventListener("pointercancel",this._onPointerUp),this.domElement.removeEventListener("wheel",this._onMouseWheel),this.domElement.removeEventListener("contextmenu",this._onContextMenu),this.stopListenToKeyEvents(),this.domElement.ownerDocument.removeEventListener("keydown",this._interceptControlDown,{capture:!0}),this.domElement.ownerDocument.removeEventListener("keyup",this._interceptControlUp,{capture:!0}),this._controlActive=!1,this._pointers.length=0,this._pointerPositions={},this.domElement.style.touchAction="",this.domElement.style.cursor="auto"}dispose(){this.disconnect()}getPolarAngle(){return this._spherical.phi}getAzimuthalAngle(){return this._spherical.theta}getDistance(){return this.object.position.distanceTo(this.target)}listenToKeyEvents(e){e.addEventListener("keydown",this._onKeyDown),this._domElementKeyEvents=e}stopListenToKeyEvents(){this._domElementKeyEvents!==null&&(this._domElementKeyEvents.removeEventListener("keydown",this._onKeyDown),this._domElementKeyEvents=null)}saveState(){this.target0.copy(this.target),this.position0.copy(this.object.position),this.zoom0=this.object.zoom}reset(){this.target.copy(this.target0),this.object.position.copy(this.position0),this.object.zoom=this.zoom0,this.object.updateProjectionMatrix(),this.dispatchEvent(ng),this.update(),this.state=Lt.NONE}pan(e,t){this._pan(e,t),this.update()}dollyIn(e){this._dollyIn(e),this.update()}dollyOut(e){this._dollyOut(e),this.update()}rotateLeft(e){this._rotateLeft(e),this.update()}rotateUp(e){this._rotateUp(e),this.update()}update(e=null){const t=this.object.position;En.copy(t).sub(this.target),En.applyQuaternion(this._quat),this._spherical.setFromVector3(En),this.autoRotate&&this.state===Lt.NONE&&this._rotateLeft(this._getAutoRotationAngle(e)),this.enableDamping?(this._spherical.theta+=this._sphericalDelta.theta*this.dampingFactor,this._spherical.phi+=this._sphericalDelta.phi*this.dampingFactor):(this._spherical.theta+=this._sphericalDelta.theta,this._spherical.phi+=this._sphericalDelta.phi);let n=this.minAzimuthAngle,r=this.maxAzimuthAngle;isFinite(n)&&isFinite(r)&&(n<-Math.PI?n+=ri:n>Math.PI&&(n-=ri),r<-Math.PI?r+=ri:r>Math.PI&&(r-=ri),n<=r?this._spherical.theta=Math.max(n,Math.min(r,this._spherical.theta)):this._spherical.theta=this._spherical.theta>(n+r)/2?Math.max(n,this._spherical.theta):Math.min(r,this._spherical.theta)),this._spherical.phi=Math.max(this.minPolarAngle,Math.min(this.maxPolarAngle,this._spherical.phi)),this._spherical.makeSafe(),this.enableDamping===!0?this.target.addScaledVector(this._panOffset,this.dampingFactor):this.target.add(this._panOffset),this.target.sub(this.cursor),this.target.clampLength(this.minTargetRadius,this.maxTargetRadius),this.target.add(this.cursor);let s=!1;if(this.zoomToCursor&&this._performCursorZoom||this.object.isOrthographicCamera)this._spherical.radius=this._clampDistance(this._spherical.radius);else{const o=this._spherical.radius;this._spherical.radius=this._clampDistance(this._spherical.radius*this._scale),s=o!=this._spherical.radius}if(En.setFromSpherical(this._spherical),En.applyQuaternion(this._quatInverse),t.copy(this.target).add(En),this.object.lookAt(this.target),this.enableDamping===!0?(this._sphericalDelta.theta*=1-this.dampingFactor,this._sphericalDelta.phi*=1-this.dampingFactor,this._panOffset.multiplyScalar(1-this.dampingFactor)):(this._sphericalDelta.set(0,0,0),this._panOffset.set(0,0,0)),this.zoomToCursor&&this._performCursorZoom){let o=null;if(this.object.isPerspectiveCamera){const a=En.length();o=this._clampDistance(a*this._scale);const c=a-o;this.object.position.addScaledVector(this._dollyDirection,c),this.object.updateMatrixWorld(),s=!!c}else if(this.object.isOrthographicCamera){const a=new X(this._mouse.x,this._mouse.y,0);a.unproject(this.object);const c=this.object.zoom;this.object.zoom=Math.max(this.minZoom,Math.min(this.maxZoom,this.object.zoom/this._scale)),this.object.updateProjectionMatrix(),s=c!==this.object.zoom;const l=new X(this._mouse.x,this._mouse.y,0);l.unproject(this.object),this.object.position.sub(l).add(a),this.object.updateMatrixWorld(),o=En.length()}else console.warn("WARNING: OrbitControls.js encountered an unknown camera type - zoom to cursor disabled."),this.zoomToCursor=!1;o!==null&&(this.screenSpacePanning?this.target.set(0,0,-1).transformDirection(this.object.matrix).multiplyScalar(o).add(this.object.position):(ml.origin.copy(this.object.position),ml.direction.set(0,0,-1).transformDirection(this.object.matrix),Math.abs(this.object.up.dot(ml.direction))<ST?this.object.lookAt(this.target):(ig.setFromNormalAndCoplanarPoint(this.object.up,this.target),ml.intersectPlane(ig,this.target))))}else if(this.object.isOrthographicCamera){const o=this.object.zoom;this.object.zoom=Math.max(this.minZoom,Math.min(this.maxZoom,this.object.zoom/this._scale)),o!==this.object.zoom&&(this.object.updateProjectionMatrix(),s=!0)}return this._scale=1,this._performCursorZoom=!1,s||this._lastPosition.distanceToSquared(this.object.position)>Yu||8*(1-this._lastQuaternion.dot(this.object.quaternion))>Yu||this._lastTargetPosition.distanceToSquared(this.target)>Yu?(this.dispatchEvent(ng),this._lastPosition.copy(this.object.position),this._lastQuaternion.copy(this.object.quaternion),this._lastTargetPosition.copy(this.target),!0):!1}_getAutoRotationAngle(e){return e!==null?ri/60*this.autoRotateSpeed*e:ri/60/60*this.autoRotateSpeed}_getZoomScale(e){const t=Math.abs(e*.01);return Math.pow(.95,this.zoomSpeed*t)}_rotateLeft(e){this._sphericalDelta.theta-=e}_rotateUp(e){this._sphericalDelta.phi-=e}_panLeft(e,t){En.setFromMatrixColumn(t,0),En.multiplyScalar(-e),this._panOffset.add(En)}_panUp(e,t){this.screenSpacePanning===!0?En.setFromMatrixColumn(t,1):(En.setFromMatrixColumn(t,0),En.crossVectors(this.object.up,En)),En.multiplyScalar(e),this._panOffset.add(En)}_pan(e,t){const n=this.domElement;if(this.object.isPerspectiveCamera){const r=this.object.position;En.copy(r).sub(this.target);let s=En.length();s*=Math.tan(this.object.fov/2*Math.PI/180),this._panLeft(2*e*s/n.clientHeight,this.object.matrix),this._panUp(2*t*s/n.clientHeight,this.object.matrix)}else this.object.isOrthographicCamera?(this._panLeft(e*(this.object.right-this.object.left)/this.object.zoom/n.clientWidth,this.object.matrix),this._panUp(t*(this.object.top-this.object.bottom)/this.object.zoom/n.clientHeight,this.object.matrix)):(console.warn("WARNING: OrbitControls.js encountered an unknown camera type - pan disabled."),this.enablePan=!1)}_dollyOut(e){this.object.isPerspectiveCamera||this.object.isOrthographicCamera?this._scale/=e:(console.warn("WARNING: OrbitControls.js encountered an unknown camera type - dolly/zoom disabled."),this.enableZoom=!1)}_dollyIn(e){this.object.isPerspectiveCamera||this.object.isOrthographicCamera?this._scale*=e:(console.warn("WARNING: OrbitControls.js encountered an unknown camera type - dolly/zoom disabled."),this.enableZoom=!1)}_updateZoomParameters(e,t){if(!this.zoomToCursor)return;this._performCursorZoom=!0;const n=this.domElement.getBoundingClientRect(),r=e-n.left,s=t-n.top,o=n.width,a=n.height;this._mouse.x=r/o*2-1,this._mouse.y=-(s/a)*2+1,this._dollyDirection.set(this._mouse.x,this._mouse.y,1).unproject(this.object).sub(this.object.position).normalize()}_clampDistance(e){return Math.max(this.minDistance,Math.min(this.maxDistance,e))}_handleMouseDownRotate(e){this._rotateStart.set(e.clientX,e.clientY)}_handleMouseDownDolly(e){this._updateZoomParameters(e.clientX,e.clientY),this._dollyStart.set(e.clientX,e.clientY)}_handleMouseDownPan(e){this._panStart.set(e.clientX,e.clientY)}_handleMouseMoveRotate(e){this._rotateEnd.set(e.clientX,e.clientY),this._rotateDelta.subVectors(this._rotateEnd,this._rotateStart).multiplyScalar(this.rotateSpeed);const t=this.domElement;this._rotateLeft(ri*this._rotateDelta.x/t.clientHeight),this._rotateUp(ri*this._rotateDelta.y/t.clientHeight),this._rotateStart.copy(this._rotateEnd),this.update()}_handleMouseMoveDolly(e){this._dollyEnd.set(e.clientX,e.clientY),this._dollyDelta.subVectors(this._dollyEnd,this._dollyStart),this._dollyDelta.y>0?this._dollyOut(this._getZoomScale(this._dollyDelta.y)):this._dollyDelta.y<0&&this._dollyIn(this._getZoomScale(this._dollyDelta.y)),this._dollyStart.copy(this._dollyEnd),this.zoomToCursor&&(this._performCursorZoom=!0,this._dollyDirection.set(this._mouse.x,this._mouse.y,1).unproject(this.object).sub(this.object.position).normalize()),this.update()}_handleMouseMovePan(e){this._panEnd.set(e.clientX,e.clientY),this._panDelta.subVectors(this._panEnd,this._panStart).multiplyScalar(this.panSpeed),this._pan(this._panDelta.x,this._panDelta.y),this._panStart.copy(this._panEnd),this.update()}_handleMouseWheel(e){this._updateZoomParameters(e.clientX,e.clientY),e.deltaY<0?this._dollyIn(this._getZoomScale(e.deltaY)):e.deltaY>0&&this._dollyOut(this._getZoomScale(e.deltaY)),this.update()}_handleKeyDown(e){let t=!1;switch(e.code){case this.keys.UP:e.ctrlKey||e.metaKey||e.shiftKey?this.enableRotate&&this._rotateUp(ri*this.keyRotateSpeed/this.domElement.clientHeight):this.enablePan&&this._pan(0,this.keyPanSpeed),t=!0;break;case this.keys.BOTTOM:e.ctrlKey||e.metaKey||e.shiftKey?this.enableRotate&&this._rotateUp(-ri*this.keyRotateSpeed/this.domElement.clientHeight):this.enablePan&&this._pan(0,-this.keyPanSpeed),t=!0;break;case this.keys.LEFT:e.ctrlKey||e.metaKey||e.shiftKey?this.enableRotate&&this._rotateLeft(ri*this.keyRotateSpeed/this.domElement.clientHeight):this.enablePan&&this._pan(this.keyPanSpeed,0),t=!0;break;case this.keys.RIGHT:e.ctrlKey||e.metaKey||e.shiftKey?this.enableRotate&&this._rotateLeft(-ri*this.keyRotateSpeed/this.domElement.clientHeight):this.enablePan&&this._pan(-this.keyPanSpeed,0),t=!0;break}t&&(e.preventDefault(),this.update())}_handleTouchStartRotate(e){if(this._pointers.length===1)this._rotateStart.set(e.pageX,e.pageY);else{const t=this._getSecondPointerPosition(e),n=.5*(e.pageX+t.x),r=.5*(e.pageY+t.y);this._rotateStart.set(n,r)}}_handleTouchStartPan(e){if(this._pointers.length===1)this._panStart.set(e.pageX,e.pageY);else{const t=this._getSecondPointerPosition(e),n=.5*(e.pageX+t.x),r=.5*(e.pageY+t.y);this._panStart.set(n,r)}}_handleTouchStartDolly(e){const t=this._getSecondPointerPosition(e),n=e.pageX-t.x,r=e.pageY-t.y,s=Math.sqrt(n*n+r*r);this._dollyStart.set(0,s)}_handleTouchStartDollyPan(e){this.enableZoom&&this._handleTouchStartDolly(e),this.enablePan&&this._handleTouchStartPan(e)}_handleTouchStartDollyRotate(e){this.enableZoom&&this._handleTouchStartDolly(e),this.enableRotate&&this._handleTouchStartRotate(e)}_handleTouchMoveRotate(e){if(this._pointers.length==1)this._rotateEnd.set(e.pageX,e.pageY);else{const n=this._getSecondPointerPosition(e),r=.5*(e.pageX+n.x),s=.5*(e.pageY+n.y);this._rotateEnd.set(r,s)}this._rotateDelta.subVectors(this._rotateEnd,this._rotateStart).multiplyScalar(this.rotateSpeed);const t=this.domElement;this._rotateLeft(ri*this._rotateDelta.x/t.clientHeight),this._rotateUp(ri*this._rotateDelta.y/t.clientHeight),this._rotateStart.copy(this._rotateEnd)}_handleTouchMovePan(e){if(this._pointers.length===1)this._panEnd.set(e.pageX,e.pageY);else{const t=this._getSecondPointerPosition(e),n=.5*(e.pageX+t.x),r=.5*(e.pageY+t.y);this._panEnd.set(n,r)}this._panDelta.subVectors(this._panEnd,this._panStart).multiplyScalar(this.panSpeed),this._pan(this._panDelta.x,this._panDelta.y),this._panStart.copy(this._panEnd)}_handleTouchMoveDolly(e){const t=this._getSecondPointerPosition(e),n=e.pageX-t.x,r=e.pageY-t.y,s=Math.sqrt(n*n+r*r);this._dollyEnd.set(0,s),this._dollyDelta.set(0,Math.pow(this._dollyEnd.y/this._dollyStart.y,this.zoomSpeed)),this._dollyOut(this._dollyDelta.y),this._dollyStart.copy(this._dollyEnd);const o=(e.pageX+t.x)*.5,a=(e.pageY+t.y)*.5;this._updateZoomParameters(o,a)}_handleTouchMoveDollyPan(e){this.enableZoom&&this._handleTouchMoveDolly(e),this.enablePan&&this._handleTouchMovePan(e)}_handleTouchMoveDollyRotate(e){this.enableZoom&&this._handleTouchMoveDolly(e),this.enableRotate&&this._handleTouchMoveRotate(e)}_addPointer(e){this._pointers.push(e.pointerId)}_removePointer(e){delete this._pointerPositions[e.pointerId];for(let t=0;t<this._pointers.length;t++)if(this._pointers[t]==e.pointerId){this._pointers.splice(t,1);return}}_isTrackingPointer(e){for(let t=0;t<this._pointers.length;t++)if(this._pointers[t]==e.pointerId)return!0;return!1}_trackPointer(e){let t=this._pointerPositions[e.pointerId];t===void 0&&(t=new nt,this._pointerPositions[e.pointerId]=t),t.set(e.pageX,e.pageY)}_getSecondPointerPosition(e){const t=e.pointerId===this._pointers[0]?this._pointers[1]:this._pointers[0];return this._pointerPositions[t]}_customWheelEvent(e){const t=e.deltaMode,n={clientX:e.clientX,clientY:e.clientY,deltaY:e.deltaY};switch(t){case 1:n.deltaY*=16;break;case 2:n.deltaY*=100;break}return e.ctrlKey&&!this._controlActive&&(n.deltaY*=10),n}}function bT(i){this.enabled!==!1&&(this._pointers.length===0&&(this.domElement.setPointerCapture(i.pointerId),this.domElement.ownerDocument.addEventListener("pointermove",this._onPointerMove),this.domElement.ownerDocument.addEventListener("pointerup",this._onPointerUp)),!this._isTrackingPointer(i)&&(this._addPointer(i),i.pointerType==="touch"?this._onTouchStart(i):this._onMouseDown(i),this._cursorStyle==="grab"&&(this.domElement.style.cursor="grabbing")))}function ET(i){this.enabled!==!1&&(i.pointerType==="touch"?this._onTouchMove(i):this._onMouseMove(i))}function wT(i){switch(this._removePointer(i),this._pointers.length){case 0:this.domElement.releasePointerCapture(i.pointerId),this.domElement.ownerDocument.removeEventListener("pointermove",this._onPointerMove),this.domElement.ownerDocument.removeEventListener("pointerup",this._onPointerUp),this.dispatchEvent(N0),this.state=Lt.NONE,this._cursorStyle==="grab"&&(this.domElement.style.cursor="grab");break;case 1:const e=this._pointers[0],t=this._pointerPositions[e];this._onTouchStart({pointerId:e,pageX:t.x,pageY:t.y});break}}function TT(i){let e;switch(i.button){case 0:e=this.mouseButtons.LEFT;break;case 1:e=this.mouseButtons.MIDDLE;break;case 2:e=this.mouseButtons.RIGHT;break;default:e=-1}switch(e){case co.DOLLY:if(this.enableZoom===!1)return;this._handleMouseDownDolly(i),this.state=Lt.DOLLY;break;case co.ROTATE:if(i.ctrlKey||i.metaKey||i.shiftKey){if(this.enablePan===!1)return;this._handleMouseDownPan(i),this.state=Lt.PAN}else{if(this.enableRotate===!1)return;this._handleMouseDownRotate(i),this.state=Lt.ROTATE}break;case co.PAN:if(i.ctrlKey||i.metaKey||i.shiftKey){if(this.enableRotate===!1)return;this._handleMouseDownRotate(i),this.state=Lt.ROTATE}else{if(this.enablePan===!1)return;this._handleMouseDownPan(i),this.state=Lt.PAN}break;default:this.state=Lt.NONE}this.state!==Lt.NONE&&this.dispatchEvent(jf)}function AT(i){switch(this.state){case Lt.ROTATE:if(this.enableRotate===!1)return;this._handleMouseMoveRotate(i);break;case Lt.DOLLY:if(this.enableZoom===!1)return;this._handleMouseMoveDolly(i);break;case Lt.PAN:if(this.enablePan===!1)return;this._handleMouseMovePan(i);break}}function RT(i){this.enabled===!1||this.enableZoom===!1||this.state!==Lt.NONE||(i.preventDefault(),this.dispatchEvent(jf),this._handleMouseWheel(this._customWheelEvent(i)),this.dispatchEvent(N0))}function CT(i){this.enabled!==!1&&this._handleKeyDown(i)}function PT(i){switch(this._trackPointer(i),this._pointers.length){case 1:switch(this.touches.ONE){case io.ROTATE:if(this.enableRotate===!1){this.state=Lt.NONE;break}this._handleTouchStartRotate(i),this.state=Lt.TOUCH_ROTATE;break;case io.PAN:if(this.enablePan===!1){this.state=Lt.NONE;break}this._handleTouchStartPan(i),this.state=Lt.TOUCH_PAN;break;default:this.state=Lt.NONE}break;case 2:switch(this.touches.TWO){case io.DOLLY_PAN:if(this.enableZoom===!1&&this.enablePan===!1)return;this._handleTouchStartDollyPan(i),this.state=Lt.TOUCH_DOLLY_PAN;break;case io.DOLLY_ROTATE:if(this.enableZoom===!1&&this.enableRotate===!1)return;this._handleTouchStartDollyRotate(i),this.state=Lt.TOUCH_DOLLY_ROTATE;break;default:this.state=Lt.NONE}break;default:this.state=Lt.NONE}this.state!==Lt.NONE&&this.dispatchEvent(jf)}function LT(i){switch(this._trackPointer(i),this.state){case Lt.TOUCH_ROTATE:if(this.enableRotate===!1)return;this._handleTouchMoveRotate(i),this.update();break;case Lt.TOUCH_PAN:if(this.enablePan===!1)return;this._handleTouchMovePan(i),this.update();break;case Lt.TOUCH_DOLLY_PAN:if(this.enableZoom===!1&&this.enablePan===!1)return;this._handleTouchMoveDollyPan(i),this.update();break;case Lt.TOUCH_DOLLY_ROTATE:if(this.enableZoom===!1&&this.enableRotate===!1)return;this._handleTouchMoveDollyRotate(i),this.update();break;default:this.state=Lt.NONE}}function DT(i){this.enabled!==!1&&i.preventDefault()}function IT(i){i.key==="Control"&&(this._controlActive=!0,this.domElement.ownerDocument.addEventListener("keyup",this._interceptControlUp,{passive:!0,capture:!0}))}function NT(i){i.key==="Control"&&(this._controlActive=!1,this.domElement.ownerDocument.removeEventListener("keyup",this._interceptControlUp,{passive:!0,capture:!0}))}const cs=new bM,cn=new X,Gr=new X,Qt=new Fn,rg={X:new X(1,0,0),Y:new X(0,1,0),Z:new X(0,0,1)},$u={type:"change"},sg={type:"mouseDown",mode:null},og={type:"mouseUp",mode:null},ag={type:"objectChange"};class UT extends M0{constructor(e,t=null){super(void 0,t);const n=new HT(this);this._root=n;const r=new GT;this._gizmo=r,n.add(r);const s=new VT;this._plane=s,n.add(s);const o=this;function a(M,E){let C=E;Object.defineProperty(o,M,{get:function(){return C!==void 0?C:E},set:function(A){C!==A&&(C=A,s[M]=A,r[M]=A,o.dispatchEvent({type:M+"-changed",value:A}),o.dispatchEvent($u))}}),o[M]=E,s[M]=E,r[M]=E}a("camera",e),a("object",void 0),a("enabled",!0),a("axis",null),a("mode","translate"),a("translationSnap",null),a("rotationSnap",null),a("scaleSnap",null),a("space","world"),a("size",1),this.viewport=null,a("dragging",!1),a("showX",!0),a("showY",!0),a("showZ",!0),a("showXY",!0),a("showYZ",!0),a("showXZ",!0),a("showXYZE",!0),a("showE",!0),a("minX",-1/0),a("maxX",1/0),a("minY",-1/0),a("maxY",1/0),a("minZ",-1/0),a("maxZ",1/0);const c=new X,l=new X,h=new Fn,d=new Fn,f=new X,p=new Fn,_=new X,b=new X,g=new X,v=0,S=new X;a("worldPosition",c),a("worldPositionStart",l),a("worldQuaternion",h),a("worldQuaternionStart",d),a("cameraPosition",f),a("cameraQuaternion",p),a("pointStart",_),a("pointEnd",b),a("rotationAxis",g),a("rotationAngle",v),a("eye",S),this._offset=new X,this._startNorm=new X,this._endNorm=new X,this._cameraScale=new X,this._parentPosition=new X,this._parentQuaternion=new Fn,this._parentQuaternionInv=new Fn,this._parentScale=new X,this._worldScaleStart=new X,this._worldQuaternionInv=new Fn,this._worldScale=new X,this._positionStart=new X,this._quaternionStart=new Fn,this._scaleStart=new X,this._getPointer=FT.bind(this),this._onPointerDown=kT.bind(this),this._onPointerHover=OT.bind(this),this._onPointerMove=BT.bind(this),this._onPointerUp=zT.bind(this),t!==null&&this.connect(t)}connect(e){super.connect(e),this.domElement.addEventListener("pointerdown",this._onPointerDown),this.domElement.addEventListener("pointermove",this._onPointerHover),this.domElement.addEventListener("pointerup",this._onPointerUp),this.domElement.style.touchAction="none"}disconnect(){this.domElement.removeEventListener("pointerdown",this._onPointerDown),this.domElement.removeEventListener("pointermove",this._onPointerHover),this.domElement.removeEventListener("pointermove",this._onPointerMove),this.domElement.removeEventListener("pointerup",this._onPointerUp),this.domElement.style.touchAction=""}getHelper(){return this._root}pointerHover(e){if(this.object===void 0||this.dragging===!0)return;e!==null&&cs.setFromCamera(e,this.camera);const t=Ku(this._gizmo.picker[this.mode],cs);t?this.axis=t.object.name:this.axis=null}pointerDown(e){if(!(this.object===void 0||this.dragging===!0||e!=null&&e.button!==0)&&this.axis!==null){e!==null&&cs.setFromCamera(e,this.camera);const t=Ku(this._plane,cs,!0);t&&(this.object.updateMatrixWorld(),this.object.parent.updateMatrixWorld(),this._positionStart.copy(this.object.position),this._quaternionStart.copy(this.object.quaternion),this._scaleStart.copy(this.object.scale),this.object.matrixWorld.decompose(this.worldPositionStart,this.worldQuaternionStart,this._worldScaleStart),this.pointStart.copy(t.point).sub(this.worldPositionStart)),this.dragging=!0,sg.mode=this.mode,this.dispatchEvent(sg)}}pointerMove(e){const t=this.axis,n=this.mode,r=this.object;let s=this.space;if(n==="scale"?s="local":(t==="E"||t==="XYZE"||t==="XYZ")&&(s="world"),r===void 0||t===null||this.dragging===!1||e!==null&&e.button!==-1)return;e!==null&&cs.setFromCamera(e,this.camera);const o=Ku(this._plane,cs,!0);if(o){if(this.pointEnd.copy(o.point).sub(this.worldPositionStart),n==="translate")this._offset.copy(this.pointEnd).sub(this.pointStart),s==="local"&&t!=="XYZ"&&this._offset.applyQuaternion(this._worldQuaternionInv),t.indexOf("X")===-1&&(this._offset.x=0),t.indexOf("Y")===-1&&(this._offset.y=0),t.indexOf("Z")===-1&&(this._offset.z=0),s==="local"&&t!=="XYZ"?this._offset.applyQuaternion(this._quaternionStart).divide(this._parentScale):this._offset.applyQuaternion(this._parentQuaternionInv).divide(this._parentScale),r.position.copy(this._offset).add(this._positionStart),this.translationSnap&&(s==="local"&&(r.position.applyQuaternion(Qt.copy(this._quaternionStart).invert()),t.search("X")!==-1&&(r.position.x=Math.round(r.position.x/this.translationSnap)*this.translationSnap),t.search("Y")!==-1&&(r.position.y=Math.round(r.position.y/this.translationSnap)*this.translationSnap),t.search("Z")!==-1&&(r.position.z=Math.round(r.position.z/this.translationSnap)*this.translationSnap),r.position.applyQuaternion(this._quaternionStart)),s==="world"&&(r.getWorldPosition(cn),t.search("X")!==-1&&(cn.x=Math.round(cn.x/this.translationSnap)*this.translationSnap),t.search("Y")!==-1&&(cn.y=Math.round(cn.y/this.translationSnap)*this.translationSnap),t.search("Z")!==-1&&(cn.z=Math.round(cn.z/this.translationSnap)*this.translationSnap),r.position.copy(r.parent.worldToLocal(cn)))),r.position.x=Math.max(this.minX,Math.min(this.maxX,r.position.x)),r.position.y=Math.max(this.minY,Math.min(this.maxY,r.position.y)),r.position.z=Math.max(this.minZ,Math.min(this.maxZ,r.position.z));else if(n==="scale"){if(t.search("XYZ")!==-1){let a=this.pointEnd.length()/this.pointStart.length();this.pointEnd.dot(this.pointStart)<0&&(a*=-1),Gr.set(a,a,a)}else cn.copy(this.pointStart),Gr.copy(this.pointEnd),cn.applyQuaternion(this._worldQuaternionInv),Gr.applyQuaternion(this._worldQuaternionInv),Gr.divide(cn),t.search("X")===-1&&(Gr.x=1),t.search("Y")===-1&&(Gr.y=1),t.search("Z")===-1&&(Gr.z=1);r.scale.copy(this._scaleStart).multiply(Gr),this.scaleSnap&&(t.search("X")!==-1&&(r.scale.x=Math.round(r.scale.x/this.scaleSnap)*this.scaleSnap||this.scaleSnap),t.search("Y")!==-1&&(r.scale.y=Math.round(r.scale.y/this.scaleSnap)*this.scaleSnap||this.scaleSnap),t.search("Z")!==-1&&(r.scale.z=Math.round(r.scale.z/this.scaleSnap)*this.scaleSnap||this.scaleSnap))}else if(n==="rotate"){this._offset.copy(this.pointEnd).sub(this.pointStart);const a=20/this.worldPosition.distanceTo(cn.setFromMatrixPosition(this.camera.matrixWorld));let c=!1;t==="XYZE"?(this.rotationAxis.copy(this._offset).cross(this.eye).normalize(),this.rotationAngle=this._offset.dot(cn.copy(this.rotationAxis).cross(this.eye))*a):(t==="X"||t==="Y"||t==="Z")&&(this.rotationAxis.copy(rg[t]),cn.copy(rg[t]),s==="local"&&cn.applyQuaternion(this.worldQuaternion),cn.cross(this.eye),cn.length()===0?c=!0:this.rotationAngle=this._offset.dot(cn.normalize())*a),(t==="E"||c)&&(this.rotationAxis.copy(this.eye),this.rotationAngle=this.pointEnd.angleTo(this.pointStart),this._startNorm.copy(this.pointStart).normalize(),this._endNorm.copy(this.pointEnd).normalize(),this.rotationAngle*=this._endNorm.cross(this._startNorm).dot(this.eye)<0?1:-1),this.rotationSnap&&(this.rotationAngle=Math.round(this.rotationAngle/this.rotationSnap)*this.rotationSnap),s==="local"&&t!=="E"&&t!=="XYZE"?(r.quaternion.copy(this._quaternionStart),r.quaternion.multiply(Qt.setFromAxisAngle(this.rotationAxis,this.rotationAngle)).normalize()):(this.rotationAxis.applyQuaternion(this._parentQuaternionInv),r.quaternion.copy(Qt.setFromAxisAngle(this.rotationAxis,this.rotationAngle)),r.quaternion.multiply(this._quaternionStart).normalize())}this.dispatchEvent($u),this.dispatchEvent(ag)}}pointerUp(e){e!==null&&e.button!==0||(this.dragging&&this.axis!==null&&(og.mode=this.mode,this.dispatchEvent(og)),this.dragging=!1,this.axis=null)}dispose(){this.disconnect(),this._root.dispose()}attach(e){return this.object=e,this._root.visible=!0,this}detach(){return this.object=void 0,this.axis=null,this._root.visible=!1,this}reset(){this.enabled&&this.dragging&&(this.object.position.copy(this._positionStart),this.object.quaternion.copy(this._quaternionStart),this.object.scale.copy(this._scaleStart),this.dispatchEvent($u),this.dispatchEvent(ag),this.pointStart.copy(this.pointEnd))}getRaycaster(){return cs}getMode(){return this.mode}setMode(e){this.mode=e}setTranslationSnap(e){this.translationSnap=e}setRotationSnap(e){this.rotationSnap=e}setScaleSnap(e){this.scaleSnap=e}setSize(e){this.size=e}setSpace(e){this.space=e}setColors(e,t,n,r){const s=this._gizmo.materialLib;s.xAxis.color.set(e),s.yAxis.color.set(t),s.zAxis.color.set(n),s.active.color.set(r),s.xAxisTransparent.color.set(e),s.yAxisTransparent.color.set(t),s.zAxisTransparent.color.set(n),s.activeTransparent.color.set(r),s.xAxis._color&&s.xAxis._color.set(e),s.yAxis._color&&s.yAxis._color.set(t),s.zAxis._color&&s.zAxis._color.set(n),s.active._color&&s.active._color.set(r),s.xAxisTransparent._color&&s.xAxisTransparent._color.set(e),s.yAxisTransparent._color&&s.yAxisTransparent._color.set(t),s.zAxisTransparent._color&&s.zAxisTransparent._color.set(n),s.activeTransparent._color&&s.activeTransparent._color.set(r)}}function FT(i){if(this.domElement.ownerDocument.pointerLockElement)return{x:0,y:0,button:i.button};{const e=this.domElement.getBoundingClientRect(),t=this.viewport;let n,r,s,o;return t!==null?(n=t.x,r=e.height-t.y-t.w,s=t.z,o=t.w):(n=0,r=0,s=e.width,o=e.height),{x:(i.clientX-e.left-n)/s*2-1,y:-(i.clientY-e.top-r)/o*2+1,button:i.button}}}function OT(i){if(this.enabled)switch(i.pointerType){case"mouse":case"pen":this.pointerHover(this._getPointer(i));break}}function kT(i){this.enabled&&(document.pointerLockElement||this.domElement.setPointerCapture(i.pointerId),this.domElement.addEventListener("pointermove",this._onPointerMove),this.pointerHover(this._getPointer(i)),this.pointerDown(this._getPointer(i)))}function BT(i){this.enabled&&this.pointerMove(this._getPointer(i))}function zT(i){this.enabled&&(this.domElement.releasePointerCapture(i.pointerId),this.domElement.removeEventListener("pointermove",this._onPointerMove),this.pointerUp(this._getPointer(i)))}function Ku(i,e,t){const n=e.intersectObject(i,!0);for(let r=0;r<n.length;r++)if(n[r].object.visible||t)return n[r];return!1}const gl=new Ar,zt=new X(0,1,0),lg=new X(0,0,0),cg=new yt,_l=new Fn,Ul=new Fn,Ji=new X,ic=new yt,na=new X(1,0,0),ps=new X(0,1,0),ia=new X(0,0,1),vl=new X,qo=new X,Yo=new X;class HT extends fn{constructor(e){super(),this.isTransformControlsRoot=!0,this.controls=e,this.visible=!1}updateMatrixWorld(e){const t=this.controls;t.object!==void 0&&(t.object.updateMatrixWorld(),t.object.parent===null?console.error("TransformControls: The attached 3D object must be a part of the scene graph."):t.object.parent.matrixWorld.decompose(t._parentPosition,t._parentQuaternion,t._parentScale),t.object.matrixWorld.decompose(t.worldPosition,t.worldQuaternion,t._worldScale),t._parentQuaternionInv.copy(t._parentQuaternion).invert(),t._worldQuaternionInv.copy(t.worldQuaternion).invert()),t.camera.updateMatrixWorld(),t.camera.matrixWorld.decompose(t.cameraPosition,t.cameraQuaternion,t._cameraScale),t.camera.isOrthographicCamera?t.camera.getWorldDirection(t.eye).negate():t.eye.copy(t.cameraPosition).sub(t.worldPosition).normalize(),this.parent&&(ic.copy(this.parent.matrixWorld).invert(),ic.decompose(this.position,this.quaternion,this.scale)),super.updateMatrixWorld(e)}dispose(){this.traverse(function(e){e.geometry&&e.geometry.dispose(),e.material&&e.material.dispose()})}}class GT extends fn{constructor(){super(),this.isTransformControlsGizmo=!0,this.type="TransformControlsGizmo";const e=new qf({depthTest:!1,depthWrite:!1,fog:!1,toneMapped:!1,transparent:!0}),t=new so({depthTest:!1,depthWrite:!1,fog:!1,toneMapped:!1,transparent:!0}),n=e.clone();n.opacity=.15;const r=t.clone();r.opacity=.5;const s=e.clone();s.color.setHex(16711680);const o=e.clone();o.color.setHex(65280);const a=e.clone();a.color.setHex(255);const c=e.clone();c.color.setHex(16711680),c.opacity=.5;const l=e.clone();l.color.setHex(65280),l.opacity=.5;const h=e.clone();h.color.setHex(255),h.opacity=.5;const d=e.clone();d.opacity=.25;const f=e.clone();f.color.setHex(16776960),f.opacity=.25;const p=e.clone();p.color.setHex(16776960);const _=e.clone();_.color.setHex(7895160),this.materialLib={xAxis:s,yAxis:o,zAxis:a,active:p,xAxisTransparent:c,yAxisTransparent:l,zAxisTransparent:h,activeTransparent:f};const b=new qn(0,.04,.1,12);b.translate(0,.05,0);const g=new nn(.08,.08,.08);g.translate(0,.04,0);const v=new hn;v.setAttribute("position",new Mt([0,0,0,1,0,0],3));const S=new qn(.0075,.0075,.5,3);S.translate(0,.25,0);function M(q,re){const $=new gs(q,.0075,3,64,re*Math.PI*2);return $.rotateY(Math.PI/2),$.rotateX(Math.PI/2),$}function E(){const q=new hn;return q.setAttribute("position",new Mt([0,0,0,1,1,1],3)),q}const C={X:[[new ze(b,s),[.5,0,0],[0,0,-Math.PI/2]],[new ze(b,s),[-.5,0,0],[0,0,Math.PI/2]],[new ze(S,s),[0,0,0],[0,0,-Math.PI/2]]],Y:[[new ze(b,o),[0,.5,0]],[new ze(b,o),[0,-.5,0],[Math.PI,0,0]],[new ze(S,o)]],Z:[[new ze(b,a),[0,0,.5],[Math.PI/2,0,0]],[new ze(b,a),[0,0,-.5],[-Math.PI/2,0,0]],[new ze(S,a),null,[Math.PI/2,0,0]]],XYZ:[[new ze(new oo(.1,0),d),[0,0,0]]],XY:[[new ze(new nn(.15,.15,.01),h),[.15,.15,0]]],YZ:[[new ze(new nn(.15,.15,.01),c),[0,.15,.15],[0,Math.PI/2,0]]],XZ:[[new ze(new nn(.15,.15,.01),l),[.15,0,.15],[-Math.PI/2,0,0]]]},A={X:[[new ze(new qn(.2,0,.6,4),n),[.3,0,0],[0,0,-Math.PI/2]],[new ze(new qn(.2,0,.6,4),n),[-.3,0,0],[0,0,Math.PI/2]]],Y:[[new ze(new qn(.2,0,.6,4),n),[0,.3,0]],[new ze(new qn(.2,0,.6,4),n),[0,-.3,0],[0,0,Math.PI]]],Z:[[new ze(new qn(.2,0,.6,4),n),[0,0,.3],[Math.PI/2,0,0]],[new ze(new qn(.2,0,.6,4),n),[0,0,-.3],[-Math.PI/2,0,0]]],XYZ:[[new ze(new oo(.2,0),n)]],XY:[[new ze(new nn(.2,.2,.01),n),[.15,.15,0]]],YZ:[[new ze(new nn(.2,.2,.01),n),[0,.15,.15],[0,Math.PI/2,0]]],XZ:[[new ze(new nn(.2,.2,.01),n),[.15,0,.15],[-Math.PI/2,0,0]]]},m={START:[[new ze(new oo(.01,2),r),null,null,null,"helper"]],END:[[new ze(new oo(.01,2),r),null,null,null,"helper"]],DELTA:[[new tr(E(),r),null,null,null,"helper"]],X:[[new tr(v,r),[-1e3,0,0],null,[1e6,1,1],"helper"]],Y:[[new tr(v,r),[0,-1e3,0],[0,0,Math.PI/2],[1e6,1,1],"helper"]],Z:[[new tr(v,r),[0,0,-1e3],[0,-Math.PI/2,0],[1e6,1,1],"helper"]]},T={XYZE:[[new ze(M(.5,1),_),null,[0,Math.PI/2,0]]],X:[[new ze(M(.5,.5),s)]],Y:[[new ze(M(.5,.5),o),null,[0,0,-Math.PI/2]]],Z:[[new ze(M(.5,.5),a),null,[0,Math.PI/2,0]]],E:[[new ze(M(.75,1),f),null,[0,Math.PI/2,0]]]},O={AXIS:[[new tr(v,r),[-1e3,0,0],null,[1e6,1,1],"helper"]]},D={XYZE:[[new ze(new _c(.25,10,8),n)]],X:[[new ze(new gs(.5,.1,4,24),n),[0,0,0],[0,-Math.PI/2,-Math.PI/2]]],Y:[[new ze(new gs(.5,.1,4,24),n),[0,0,0],[Math.PI/2,0,0]]],Z:[[new ze(new gs(.5,.1,4,24),n),[0,0,0],[0,0,-Math.PI/2]]],E:[[new ze(new gs(.75,.1,2,24),n)]]},F={X:[[new ze(g,s),[.5,0,0],[0,0,-Math.PI/2]],[new ze(S,s),[0,0,0],[0,0,-Math.PI/2]],[new ze(g,s),[-.5,0,0],[0,0,Math.PI/2]]],Y:[[new ze(g,o),[0,.5,0]],[new ze(S,o)],[new ze(g,o),[0,-.5,0],[0,0,Math.PI]]],Z:[[new ze(g,a),[0,0,.5],[Math.PI/2,0,0]],[new ze(S,a),[0,0,0],[Math.PI/2,0,0]],[new ze(g,a),[0,0,-.5],[-Math.PI/2,0,0]]],XY:[[new ze(new nn(.15,.15,.01),h),[.15,.15,0]]],YZ:[[new ze(new nn(.15,.15,.01),c),[0,.15,.15],[0,Math.PI/2,0]]],XZ:[[new ze(new nn(.15,.15,.01),l),[.15,0,.15],[-Math.PI/2,0,0]]],XYZ:[[new ze(new nn(.1,.1,.1),d)]]},V={X:[[new ze(new qn(.2,0,.6,4),n),[.3,0,0],[0,0,-Math.PI/2]],[new ze(new qn(.2,0,.6,4),n),[-.3,0,0],[0,0,Math.PI/2]]],Y:[[new ze(new qn(.2,0,.6,4),n),[0,.3,0]],[new ze(new qn(.2,0,.6,4),n),[0,-.3,0],[0,0,Math.PI]]],Z:[[new ze(new qn(.2,0,.6,4),n),[0,0,.3],[Math.PI/2,0,0]],[new ze(new qn(.2,0,.6,4),n),[0,0,-.3],[-Math.PI/2,0,0]]],XY:[[new ze(new nn(.2,.2,.01),n),[.15,.15,0]]],YZ:[[new ze(new nn(.2,.2,.01),n),[0,.15,.15],[0,Math.PI/2,0]]],XZ:[[new ze(new nn(.2,.2,.01),n),[.15,0,.15],[-Math.PI/2,0,0]]],XYZ:[[new ze(new nn(.2,.2,.2),n),[0,0,0]]]},J={X:[[new tr(v,r),[-1e3,0,0],null,[1e6,1,1],"helper"]],Y:[[new tr(v,r),[0,-1e3,0],[0,0,Math.PI/2],[1e6,1,1],"helper"]],Z:[[new tr(v,r),[0,0,-1e3],[0,-Math.PI/2,0],[1e6,1,1],"helper"]]};function k(q){const re=new fn;for(const $ in q)for(let se=q[$].length;se--;){const ne=q[$][se][0].clone(),Z=q[$][se][1],ie=q[$][se][2],de=q[$][se][3],he=q[$][se][4];ne.name=$,ne.tag=he,Z&&ne.position.set(Z[0],Z[1],Z[2]),ie&&ne.rotation.set(ie[0],ie[1],ie[2]),de&&ne.scale.set(de[0],de[1],de[2]),ne.updateMatrix();const ae=ne.geometry.clone();ae.applyMatrix4(ne.matrix),ne.geometry=ae,ne.renderOrder=1/0,ne.position.set(0,0,0),ne.rotation.set(0,0,0),ne.scale.set(1,1,1),re.add(ne)}return re}this.gizmo={},this.picker={},this.helper={},this.add(this.gizmo.translate=k(C)),this.add(this.gizmo.rotate=k(T)),this.add(this.gizmo.scale=k(F)),this.add(this.picker.translate=k(A)),this.add(this.picker.rotate=k(D)),this.add(this.picker.scale=k(V)),this.add(this.helper.translate=k(m)),this.add(this.helper.rotate=k(O)),this.add(this.helper.scale=k(J)),this.picker.translate.visible=!1,this.picker.rotate.visible=!1,this.picker.scale.visible=!1}updateMatrixWorld(e){const n=(this.mode==="scale"?"local":this.space)==="local"?this.worldQuaternion:Ul;this.gizmo.translate.visible=this.mode==="translate",this.gizmo.rotate.visible=this.mode==="rotate",this.gizmo.scale.visible=this.mode==="scale",this.helper.translate.visible=this.mode==="translate",this.helper.rotate.visible=this.mode==="rotate",this.helper.scale.visible=this.mode==="scale";let r=[];r=r.concat(this.picker[this.mode].children),r=r.concat(this.gizmo[this.mode].children),r=r.concat(this.helper[this.mode].children);for(let s=0;s<r.length;s++){const o=r[s];o.visible=!0,o.rotation.set(0,0,0),o.position.copy(this.worldPosition);let a;if(this.camera.isOrthographicCamera?a=(this.camera.top-this.camera.bottom)/this.camera.zoom:a=this.worldPosition.distanceTo(this.cameraPosition)*Math.min(1.9*Math.tan(Math.PI*this.camera.fov/360)/this.camera.zoom,7),o.scale.set(1,1,1).multiplyScalar(a*this.size/4),o.tag==="helper"){o.visible=!1,o.name==="AXIS"?(o.visible=!!this.axis,this.axis==="X"&&(Qt.setFromEuler(gl.set(0,0,0)),o.quaternion.copy(n).multiply(Qt),Math.abs(zt.copy(na).applyQuaternion(n).dot(this.eye))>.9&&(o.visible=!1)),this.axis==="Y"&&(Qt.setFromEuler(gl.set(0,0,Math.PI/2)),o.quaternion.copy(n).multiply(Qt),Math.abs(zt.copy(ps).applyQuaternion(n).dot(this.eye))>.9&&(o.visible=!1)),this.axis==="Z"&&(Qt.setFromEuler(gl.set(0,Math.PI/2,0)),o.quaternion.copy(n).multiply(Qt),Math.abs(zt.copy(ia).applyQuaternion(n).dot(this.eye))>.9&&(o.visible=!1)),this.axis==="XYZE"&&(Qt.setFromEuler(gl.set(0,Math.PI/2,0)),zt.copy(this.rotationAxis),o.quaternion.setFromRotationMatrix(cg.lookAt(lg,zt,ps)),o.quaternion.multiply(Qt),o.visible=this.dragging),this.axis==="E"&&(o.visible=!1)):o.name==="START"?(o.position.copy(this.worldPositionStart),o.visible=this.dragging):o.name==="END"?(o.position.copy(this.worldPosition),o.visible=this.dragging):o.name==="DELTA"?(o.position.copy(this.worldPositionStart),o.quaternion.copy(this.worldQuaternionStart),cn.set(1e-10,1e-10,1e-10).add(this.worldPositionStart).sub(this.worldPosition).multiplyScalar(-1),cn.applyQuaternion(this.worldQuaternionStart.clone().invert()),o.scale.copy(cn),o.visible=this.dragging):(o.quaternion.copy(n),this.dragging?o.position.copy(this.worldPositionStart):o.position.copy(this.worldPosition),this.axis&&(o.visible=this.axis.search(o.name)!==-1));continue}o.quaternion.copy(n),this.mode==="translate"||this.mode==="scale"?(o.name==="X"&&Math.abs(zt.copy(na).applyQuaternion(n).dot(this.eye))>.99&&(o.scale.set(1e-10,1e-10,1e-10),o.visible=!1),o.name==="Y"&&Math.abs(zt.copy(ps).applyQuaternion(n).dot(this.eye))>.99&&(o.scale.set(1e-10,1e-10,1e-10),o.visible=!1),o.name==="Z"&&Math.abs(zt.copy(ia).applyQuaternion(n).dot(this.eye))>.99&&(o.scale.set(1e-10,1e-10,1e-10),o.visible=!1),o.name==="XY"&&Math.abs(zt.copy(ia).applyQuaternion(n).dot(this.eye))<.2&&(o.scale.set(1e-10,1e-10,1e-10),o.visible=!1),o.name==="YZ"&&Math.abs(zt.copy(na).applyQuaternion(n).dot(this.eye))<.2&&(o.scale.set(1e-10,1e-10,1e-10),o.visible=!1),o.name==="XZ"&&Math.abs(zt.copy(ps).applyQuaternion(n).dot(this.eye))<.2&&(o.scale.set(1e-10,1e-10,1e-10),o.visible=!1)):this.mode==="rotate"&&(_l.copy(n),zt.copy(this.eye).applyQuaternion(Qt.copy(n).invert()),o.name.search("E")!==-1&&o.quaternion.setFromRotationMatrix(cg.lookAt(this.eye,lg,ps)),o.name==="X"&&(Qt.setFromAxisAngle(na,Math.atan2(-zt.y,zt.z)),Qt.multiplyQuaternions(_l,Qt),o.quaternion.copy(Qt)),o.name==="Y"&&(Qt.setFromAxisAngle(ps,Math.atan2(zt.x,zt.z)),Qt.multiplyQuaternions(_l,Qt),o.quaternion.copy(Qt)),o.name==="Z"&&(Qt.setFromAxisAngle(ia,Math.atan2(zt.y,zt.x)),Qt.multiplyQuaternions(_l,Qt),o.quaternion.copy(Qt))),o.visible=o.visible&&(o.name.indexOf("X")===-1||this.showX),o.visible=o.visible&&(o.name.indexOf("Y")===-1||this.showY),o.visible=o.visible&&(o.name.indexOf("Z")===-1||this.showZ),o.visible=o.visible&&(o.name.indexOf("E")===-1||this.showX&&this.showY&&this.showZ),o.visible=o.visible&&(o.name.indexOf("XY")===-1||this.showXY),o.visible=o.visible&&(o.name.indexOf("YZ")===-1||this.showYZ),o.visible=o.visible&&(o.name.indexOf("XZ")===-1||this.showXZ),o.visible=o.visible&&(o.name!=="E"||this.showE),o.visible=o.visible&&(o.name!=="XYZE"||this.showXYZE),o.material._color=o.material._color||o.material.color.clone(),o.material._opacity=o.material._opacity||o.material.opacity,o.material.color.copy(o.material._color),o.material.opacity=o.material._opacity,this.enabled&&this.axis&&(o.name===this.axis?(o.material.color.copy(this.materialLib.active.color),o.material.opacity=1):this.axis.split("").some(function(c){return o.name===c})&&(o.material.color.copy(this.materialLib.active.color),o.material.opacity=1))}super.updateMatrixWorld(e)}}class VT extends ze{constructor(){super(new Ma(1e5,1e5,2,2),new qf({visible:!1,wireframe:!0,side:nr,transparent:!0,opacity:.1,toneMapped:!1})),this.isTransformControlsPlane=!0,this.type="TransformControlsPlane"}updateMatrixWorld(e){let t=this.space;switch(this.position.copy(this.worldPosition),this.mode==="scale"&&(t="local"),vl.copy(na).applyQuaternion(t==="local"?this.worldQuaternion:Ul),qo.copy(ps).applyQuaternion(t==="local"?this.worldQuaternion:Ul),Yo.copy(ia).applyQuaternion(t==="local"?this.worldQuaternion:Ul),zt.copy(qo),this.mode){case"translate":case"scale":switch(this.axis){case"X":zt.copy(this.eye).cross(vl),Ji.copy(vl).cross(zt);break;case"Y":zt.copy(this.eye).cross(qo),Ji.copy(qo).cross(zt);break;case"Z":zt.copy(this.eye).cross(Yo),Ji.copy(Yo).cross(zt);break;case"XY":Ji.copy(Yo);break;case"YZ":Ji.copy(vl);break;case"XZ":zt.copy(Yo),Ji.copy(qo);break;case"XYZ":case"E":Ji.set(0,0,0);break}break;default:Ji.set(0,0,0)}Ji.length()===0?this.quaternion.copy(this.cameraQuaternion):(ic.lookAt(cn.set(0,0,0),Ji,zt),this.quaternion.setFromRotationMatrix(ic)),super.updateMatrixWorld(e)}}De.line={worldUnits:{value:1},linewidth:{value:1},resolution:{value:new nt},dashOffset:{value:0},dashScale:{value:1},dashSize:{value:1},gapSize:{value:1}};ai.line={uniforms:Kf.merge([De.common,De.fog,De.line]),vertexShader:`
		#include <common>
		#include <color_pars_vertex>
		#include <fog_pars_vertex>
		#include <logdepthbuf_pars_vertex>
		#include <clipping_planes_pars_vertex>

		uniform float linewidth;
		uniform vec2 resolution;

		attribute vec3 instanceStart;
		attribute vec3 instanceEnd;

		attribute vec3 instanceColorStart;
		attribute vec3 instanceColorEnd;

		#ifdef WORLD_UNITS

			varying vec4 worldPos;
			varying vec3 worldStart;
			varying vec3 worldEnd;

			#ifdef USE_DASH

				varying vec2 vUv;

			#endif

		#else

			varying vec2 vUv;

		#endif

		#ifdef USE_DASH

			uniform float dashScale;
			attribute float instanceDistanceStart;
			attribute float instanceDistanceEnd;
			varying float vLineDistance;

		#endif

		float trimSegmentAlpha( const in vec4 start, const in vec4 end ) {

			// compute the interpolation factor needed to trim the segment so it terminates
			// between the camera plane and the near plane

			// conservative estimate of the near plane
			float a = projectionMatrix[ 2 ][ 2 ]; // 3nd entry in 3th column
			float b = projectionMatrix[ 3 ][ 2 ]; // 3nd entry in 4th column

			// we need different nearEstimate formula for reversed and default depth buffer
			// a is positive with a reversed depth buffer so it can be used for controlling the code flow
			float nearEstimate = ( a > 0.0 ) ? ( - b / ( a + 1.0 ) ) : ( - 0.5 * b / a );

			return ( nearEstimate - start.z ) / ( end.z - start.z );

		}

		void main() {

			#ifdef USE_COLOR

				vColor.xyz = ( position.y < 0.5 ) ? instanceColorStart : instanceColorEnd;

			#endif

			float aspect = resolution.x / resolution.y;

			// camera space
			vec4 start = modelViewMatrix * vec4( instanceStart, 1.0 );
			vec4 end = modelViewMatrix * vec4( instanceEnd, 1.0 );

			#ifdef USE_DASH

				float lineDistanceStart = dashScale * instanceDistanceStart;
				float lineDistanceEnd = dashScale * instanceDistanceEnd;

			#endif

			#ifdef WORLD_UNITS

				worldStart = start.xyz;
				worldEnd = end.xyz;

			#else

				vUv = uv;

			#endif

			// special case for perspective projection, and segments that terminate either in, or behind, the camera plane
			// clearly the gpu firmware has a way of addressing this issue when projecting into ndc space
			// but we need to perform ndc-space calculations in the shader, so we must address this issue directly
			// perhaps there is a more elegant solution -- WestLangley

			bool perspective = ( projectionMatrix[ 2 ][ 3 ] == - 1.0 ); // 4th entry in the 3rd column

			if ( perspective ) {

				if ( start.z < 0.0 && end.z >= 0.0 ) {

					float alpha = trimSegmentAlpha( start, end );
					end.xyz = mix( start.xyz, end.xyz, alpha );

					#ifdef USE_DASH

						lineDistanceEnd = mix( lineDistanceStart, lineDistanceEnd, alpha );

					#endif

				} else if ( end.z < 0.0 && start.z >= 0.0 ) {

					float alpha = trimSegmentAlpha( end, start );
					start.xyz = mix( end.xyz, start.xyz, alpha );

					#ifdef USE_DASH

						lineDistanceStart = mix( lineDistanceEnd, lineDistanceStart, alpha );

					#endif

				}

			}

			#ifdef USE_DASH

				vLineDistance = ( position.y < 0.5 ) ? lineDistanceStart : lineDistanceEnd;
				vUv = uv;

			#endif

			// clip space
			vec4 clipStart = projectionMatrix * start;
			vec4 clipEnd = projectionMatrix * end;

			// ndc space
			vec3 ndcStart = clipStart.xyz / clipStart.w;
			vec3 ndcEnd = clipEnd.xyz / clipEnd.w;

			// direction
			vec2 dir = ndcEnd.xy - ndcStart.xy;

			// account for clip-space aspect ratio
			dir.x *= aspect;
			dir = normalize( dir );

			#ifdef WORLD_UNITS

				vec3 worldDir = normalize( end.xyz - start.xyz );
				vec3 tmpFwd = perspective ? normalize( mix( start.xyz, end.xyz, 0.5 ) ) : vec3( 0.0, 0.0, - 1.0 );
				vec3 worldUp = normalize( cross( worldDir, tmpFwd ) );
				vec3 worldFwd = cross( worldDir, worldUp );
				worldPos = position.y < 0.5 ? start: end;

				// height offset
				float hw = linewidth * 0.5;
				worldPos.xyz += position.x < 0.0 ? hw * worldUp : - hw * worldUp;

				// don't extend the line if we're rendering dashes because we
				// won't be rendering the endcaps
				#ifndef USE_DASH

					// cap extension
					worldPos.xyz += position.y < 0.5 ? - hw * worldDir : hw * worldDir;

					// add width to the box
					worldPos.xyz += worldFwd * hw;

					// endcaps
					if ( position.y > 1.0 || position.y < 0.0 ) {

						worldPos.xyz -= worldFwd * 2.0 * hw;

					}

				#endif

				// project the worldpos
				vec4 clip = projectionMatrix * worldPos;

				// shift the depth of the projected points so the line
				// segments overlap neatly
				vec3 clipPose = ( position.y < 0.5 ) ? ndcStart : ndcEnd;

				// only shift the depth of vertices in front of the camera (#35137)
				if ( clip.w > 0.0 ) clip.z = clipPose.z * clip.w;

			#else

				vec2 offset = vec2( dir.y, - dir.x );
				// undo aspect ratio adjustment
				dir.x /= aspect;
				offset.x /= aspect;

				// sign flip
				if ( position.x < 0.0 ) offset *= - 1.0;

				// endcaps
				if ( position.y < 0.0 ) {

					offset += - dir;

				} else if ( position.y > 1.0 ) {

					offset += dir;

				}

				// adjust for linewidth
				offset *= linewidth;

				// adjust for clip-space to screen-space conversion // maybe resolution should be based on viewport ...
				offset /= resolution.y;

				// select end
				vec4 clip = ( position.y < 0.5 ) ? clipStart : clipEnd;

				// back to clip space
				offset *= clip.w;

				clip.xy += offset;

			#endif

			gl_Position = clip;

			vec4 mvPosition = ( position.y < 0.5 ) ? start : end; // this is an approximation

			#include <logdepthbuf_vertex>
			#include <clipping_planes_vertex>
			#include <fog_vertex>

		}
		`,fragmentShader:`
		uniform vec3 diffuse;
		uniform float opacity;
		uniform float linewidth;

		#ifdef USE_DASH

			uniform float dashOffset;
			uniform float dashSize;
			uniform float gapSize;

		#endif

		varying float vLineDistance;

		#ifdef WORLD_UNITS

			varying vec4 worldPos;
			varying vec3 worldStart;
			varying vec3 worldEnd;

			#ifdef USE_DASH

				varying vec2 vUv;

			#endif

		#else

			varying vec2 vUv;

		#endif

		#include <common>
		#include <color_pars_fragment>
		#include <fog_pars_fragment>
		#include <logdepthbuf_pars_fragment>
		#include <clipping_planes_pars_fragment>

		vec2 closestLineToLine(vec3 p1, vec3 p2, vec3 p3, vec3 p4) {

			float mua;
			float mub;

			vec3 p13 = p1 - p3;
			vec3 p43 = p4 - p3;

			vec3 p21 = p2 - p1;

			float d1343 = dot( p13, p43 );
			float d4321 = dot( p43, p21 );
			float d1321 = dot( p13, p21 );
			float d4343 = dot( p43, p43 );
			float d2121 = dot( p21, p21 );

			float denom = d2121 * d4343 - d4321 * d4321;

			float numer = d1343 * d4321 - d1321 * d4343;

			mua = numer / denom;
			mua = clamp( mua, 0.0, 1.0 );
			mub = ( d1343 + d4321 * ( mua ) ) / d4343;
			mub = clamp( mub, 0.0, 1.0 );

			return vec2( mua, mub );

		}

		void main() {

			float alpha = opacity;
			vec4 diffuseColor = vec4( diffuse, alpha );

			#include <clipping_planes_fragment>

			#ifdef USE_DASH

				if ( vUv.y < - 1.0 || vUv.y > 1.0 ) discard; // discard endcaps

				if ( mod( vLineDistance + dashOffset, dashSize + gapSize ) > dashSize ) discard; // todo - FIX

			#endif

			#ifdef WORLD_UNITS

				float len;

				if ( isOrthographic ) {

					// View rays are parallel to the z axis so the distance reduces to camera-space XY
					vec2 lineDir = worldEnd.xy - worldStart.xy;
					float t = clamp( dot( worldPos.xy - worldStart.xy, lineDir ) / dot( lineDir, lineDir ), 0.0, 1.0 );
					len = length( worldStart.xy + lineDir * t - worldPos.xy );

				} else {

					// Find the closest points on the view ray and the line segment
					vec3 rayEnd = normalize( worldPos.xyz ) * 1e5;
					vec3 lineDir = worldEnd - worldStart;
					vec2 params = closestLineToLine( worldStart, worldEnd, vec3( 0.0, 0.0, 0.0 ), rayEnd );

					vec3 p1 = worldStart + lineDir * params.x;
					vec3 p2 = rayEnd * params.y;
					vec3 delta = p1 - p2;
					len = length( delta );

				}

				float norm = len / linewidth;

				#ifndef USE_DASH

					#ifdef USE_ALPHA_TO_COVERAGE

						float dnorm = fwidth( norm );
						alpha = 1.0 - smoothstep( 0.5 - dnorm, 0.5 + dnorm, norm );

					#else

						if ( norm > 0.5 ) {

							discard;

						}

					#endif

				#endif

			#else

				#ifdef USE_ALPHA_TO_COVERAGE

					// artifacts appear on some hardware if a derivative is taken within a conditional
					float a = vUv.x;
					float b = ( vUv.y > 0.0 ) ? vUv.y - 1.0 : vUv.y + 1.0;
					float len2 = a * a + b * b;
					float dlen = fwidth( len2 );

					if ( abs( vUv.y ) > 1.0 ) {

						alpha = 1.0 - smoothstep( 1.0 - dlen, 1.0 + dlen, len2 );

					}

				#else

					if ( abs( vUv.y ) > 1.0 ) {

						float a = vUv.x;
						float b = ( vUv.y > 0.0 ) ? vUv.y - 1.0 : vUv.y + 1.0;
						float len2 = a * a + b * b;

						if ( len2 > 1.0 ) discard;

					}

				#endif

			#endif

			#include <logdepthbuf_fragment>
			#include <color_fragment>

			gl_FragColor = vec4( diffuseColor.rgb, alpha );

			#include <tonemapping_fragment>
			#include <colorspace_fragment>
			#include <fog_fragment>
			#include <premultiplied_alpha_fragment>

		}
		`};class U0 extends Qr{constructor(e){super({type:"LineMaterial",uniforms:Kf.clone(ai.line.uniforms),vertexShader:ai.line.vertexShader,fragmentShader:ai.line.fragmentShader,clipping:!0}),this.isLineMaterial=!0,this.setValues(e)}get color(){return this.uniforms.diffuse.value}set color(e){this.uniforms.diffuse.value=e}get worldUnits(){return"WORLD_UNITS"in this.defines}set worldUnits(e){e===!0!==this.worldUnits&&(this.needsUpdate=!0),e===!0?this.defines.WORLD_UNITS="":delete this.defines.WORLD_UNITS}get linewidth(){return this.uniforms.linewidth.value}set linewidth(e){this.uniforms.linewidth&&(this.uniforms.linewidth.value=e)}get dashed(){return"USE_DASH"in this.defines}set dashed(e){e===!0!==this.dashed&&(this.needsUpdate=!0),e===!0?this.defines.USE_DASH="":delete this.defines.USE_DASH}get dashScale(){return this.uniforms.dashScale.value}set dashScale(e){this.uniforms.dashScale.value=e}get dashSize(){return this.uniforms.dashSize.value}set dashSize(e){this.uniforms.dashSize.value=e}get dashOffset(){return this.uniforms.dashOffset.value}set dashOffset(e){this.uniforms.dashOffset.value=e}get gapSize(){return this.uniforms.gapSize.value}set gapSize(e){this.uniforms.gapSize.value=e}get opacity(){return this.uniforms.opacity.value}set opacity(e){this.uniforms&&(this.uniforms.opacity.value=e)}get resolution(){return this.uniforms.resolution.value}set resolution(e){this.uniforms.resolution.value.copy(e)}get alphaToCoverage(){return"USE_ALPHA_TO_COVERAGE"in this.defines}set alphaToCoverage(e){this.defines&&(e===!0!==this.alphaToCoverage&&(this.needsUpdate=!0),e===!0?this.defines.USE_ALPHA_TO_COVERAGE="":delete this.defines.USE_ALPHA_TO_COVERAGE)}}const ug=new cr,xl=new X;class F0 extends SM{constructor(){super(),this.isLineSegmentsGeometry=!0,this.type="LineSegmentsGeometry";const e=[-1,2,0,1,2,0,-1,1,0,1,1,0,-1,0,0,1,0,0,-1,-1,0,1,-1,0],t=[-1,2,1,2,-1,1,1,1,-1,-1,1,-1,-1,-2,1,-2],n=[0,2,1,2,3,1,2,4,3,4,5,3,4,6,5,6,7,5];this.setIndex(n),this.setAttribute("position",new Mt(e,3)),this.setAttribute("uv",new Mt(t,2))}applyMatrix4(e){const t=this.attributes.instanceStart,n=this.attributes.instanceEnd;return t!==void 0&&(t.applyMatrix4(e),n.applyMatrix4(e),t.needsUpdate=!0),this.boundingBox!==null&&this.computeBoundingBox(),this.boundingSphere!==null&&this.computeBoundingSphere(),this}setPositions(e){let t;e instanceof Float32Array?t=e:Array.isArray(e)&&(t=new Float32Array(e));const n=new cf(t,6,1);return this.setAttribute("instanceStart",new Kr(n,3,0)),this.setAttribute("instanceEnd",new Kr(n,3,3)),this.instanceCount=this.attributes.instanceStart.count,this.computeBoundingBox(),this.computeBoundingSphere(),this}setColors(e){let t;e instanceof Float32Array?t=e:Array.isArray(e)&&(t=new Float32Array(e));const n=new cf(t,6,1);return this.setAttribute("instanceColorStart",new Kr(n,3,0)),this.setAttribute("instanceColorEnd",new Kr(n,3,3)),this}fromWireframeGeometry(e){return this.setPositions(e.attributes.position.array),this}fromEdgesGeometry(e){return this.setPositions(e.attributes.position.array),this}fromMesh(e){return this.fromWireframeGeometry(new uM(e.geometry)),this}fromLineSegments(e){const t=e.geometry;return this.setPositions(t.attributes.position.array),this}computeBoundingBox(){this.boundingBox===null&&(this.boundingBox=new cr);const e=this.attributes.instanceStart,t=this.attributes.instanceEnd;e!==void 0&&t!==void 0&&(this.boundingBox.setFromBufferAttribute(e),ug.setFromBufferAttribute(t),this.boundingBox.union(ug))}computeBoundingSphere(){this.boundingSphere===null&&(this.boundingSphere=new Rr),this.boundingBox===null&&this.computeBoundingBox();const e=this.attributes.instanceStart,t=this.attributes.instanceEnd;if(e!==void 0&&t!==void 0){const n=this.boundingSphere.center;this.boundingBox.getCenter(n);let r=0;for(let s=0,o=e.count;s<o;s++)xl.fromBufferAttribute(e,s),r=Math.max(r,n.distanceToSquared(xl)),xl.fromBufferAttribute(t,s),r=Math.max(r,n.distanceToSquared(xl));this.boundingSphere.radius=Math.sqrt(r),isNaN(this.boundingSphere.radius)&&console.error("THREE.LineSegmentsGeometry.computeBoundingSphere(): Computed radius is NaN. The instanced position data is likely to have NaN values.",this)}}toJSON(){}}const Zu=new Wt,hg=new X,fg=new X,kn=new Wt,Bn=new Wt,Qi=new Wt,ju=new X,Ju=new yt,zn=new TM,dg=new X,yl=new cr,Sl=new Rr,er=new Wt;let ir,vs;function pg(i,e,t){return er.set(0,0,-e,1).applyMatrix4(i.projectionMatrix),er.multiplyScalar(1/er.w),er.x=vs/t.width,er.y=vs/t.height,er.applyMatrix4(i.projectionMatrixInverse),er.multiplyScalar(1/er.w),Math.abs(Math.max(er.x,er.y))}function WT(i,e){const t=i.matrixWorld,n=i.geometry,r=n.attributes.instanceStart,s=n.attributes.instanceEnd,o=Math.min(n.instanceCount,r.count);for(let a=0,c=o;a<c;a++){zn.start.fromBufferAttribute(r,a),zn.end.fromBufferAttribute(s,a),zn.applyMatrix4(t);const l=new X,h=new X;ir.distanceSqToSegment(zn.start,zn.end,h,l),h.distanceTo(l)<vs*.5&&e.push({point:h,pointOnLine:l,distance:ir.origin.distanceTo(h),object:i,face:null,faceIndex:a,uv:null,uv1:null})}}function XT(i,e,t){const n=e.projectionMatrix,s=i.material.resolution,o=i.matrixWorld,a=i.geometry,c=a.attributes.instanceStart,l=a.attributes.instanceEnd,h=Math.min(a.instanceCount,c.count),d=-e.near;ir.at(1,Qi),Qi.w=1,Qi.applyMatrix4(e.matrixWorldInverse),Qi.applyMatrix4(n),Qi.multiplyScalar(1/Qi.w),Qi.x*=s.x/2,Qi.y*=s.y/2,Qi.z=0,ju.copy(Qi),Ju.multiplyMatrices(e.matrixWorldInverse,o);for(let f=0,p=h;f<p;f++){if(kn.fromBufferAttribute(c,f),Bn.fromBufferAttribute(l,f),kn.w=1,Bn.w=1,kn.applyMatrix4(Ju),Bn.applyMatrix4(Ju),kn.z>d&&Bn.z>d)continue;if(kn.z>d){const M=kn.z-Bn.z,E=(kn.z-d)/M;kn.lerp(Bn,E)}else if(Bn.z>d){const M=Bn.z-kn.z,E=(Bn.z-d)/M;Bn.lerp(kn,E)}kn.applyMatrix4(n),Bn.applyMatrix4(n),kn.multiplyScalar(1/kn.w),Bn.multiplyScalar(1/Bn.w),kn.x*=s.x/2,kn.y*=s.y/2,Bn.x*=s.x/2,Bn.y*=s.y/2,zn.start.copy(kn),zn.start.z=0,zn.end.copy(Bn),zn.end.z=0;const b=zn.closestPointToPointParameter(ju,!0);zn.at(b,dg);const g=l0.lerp(kn.z,Bn.z,b),v=g>=-1&&g<=1,S=ju.distanceTo(dg)<vs*.5;if(v&&S){zn.start.fromBufferAttribute(c,f),zn.end.fromBufferAttribute(l,f),zn.start.applyMatrix4(o),zn.end.applyMatrix4(o);const M=new X,E=new X;ir.distanceSqToSegment(zn.start,zn.end,E,M),t.push({point:E,pointOnLine:M,distance:ir.origin.distanceTo(E),object:i,face:null,faceIndex:f,uv:null,uv1:null})}}}class qT extends ze{constructor(e=new F0,t=new U0({color:Math.random()*16777215})){super(e,t),this.isLineSegments2=!0,this.type="LineSegments2"}computeLineDistances(){const e=this.geometry,t=e.attributes.instanceStart,n=e.attributes.instanceEnd,r=new Float32Array(2*t.count);for(let o=0,a=0,c=t.count;o<c;o++,a+=2)hg.fromBufferAttribute(t,o),fg.fromBufferAttribute(n,o),r[a]=a===0?0:r[a-1],r[a+1]=r[a]+hg.distanceTo(fg);const s=new cf(r,2,1);return e.setAttribute("instanceDistanceStart",new Kr(s,1,0)),e.setAttribute("instanceDistanceEnd",new Kr(s,1,1)),this}raycast(e,t){const n=this.material.worldUnits,r=e.camera;if(r===null&&!n&&console.error('LineSegments2: "Raycaster.camera" needs to be set in order to raycast against LineSegments2 while worldUnits is set to false.'),n===!1&&(this.material.resolution.x===0||this.material.resolution.y===0))return;const s=e.params.Line2!==void 0&&e.params.Line2.threshold||0;ir=e.ray;const o=this.matrixWorld,a=this.geometry,c=this.material;vs=c.linewidth+s,a.boundingSphere===null&&a.computeBoundingSphere(),Sl.copy(a.boundingSphere).applyMatrix4(o);let l;if(n)l=vs*.5;else{const d=Math.max(r.near,Sl.distanceToPoint(ir.origin));l=pg(r,d,c.resolution)}if(Sl.radius+=l,ir.intersectsSphere(Sl)===!1)return;a.boundingBox===null&&a.computeBoundingBox(),yl.copy(a.boundingBox).applyMatrix4(o);let h;if(n)h=vs*.5;else{const d=Math.max(r.near,yl.distanceToPoint(ir.origin));h=pg(r,d,c.resolution)}yl.expandByScalar(h),ir.intersectsBox(yl)!==!1&&(n?WT(this,t):XT(this,r,t))}onBeforeRender(e){const t=this.material.uniforms;t&&t.resolution&&(e.getViewport(Zu),this.material.uniforms.resolution.value.set(Zu.z,Zu.w))}}function YT(){try{const i=document.createElement("canvas").getContext("webgl");if(!i)return"";const e=i.getExtension("WEBGL_debug_renderer_info"),t=String(i.getParameter(e?e.UNMASKED_RENDERER_WEBGL:i.RENDERER));return i.getExtension("WEBGL_lose_context")?.loseContext(),t}catch{return""}}function $T(i,e,t){if(i==null||!Number.isFinite(i))return[.55,.58,.62];if(i<e-1e-6||i>t+1e-6)return[.9,.1,.85];const n=[[0,[.17,.42,.85]],[.33,[.18,.7,.42]],[.66,[.9,.76,.16]],[1,[.85,.2,.17]]],r=Math.max(0,Math.min(1,(i-e)/Math.max(1e-9,t-e)));for(let s=1;s<n.length;s++)if(r<=n[s][0]){const[o,a]=n[s-1],[c,l]=n[s],h=(r-o)/(c-o);return[a[0]+h*(l[0]-a[0]),a[1]+h*(l[1]-a[1]),a[2]+h*(l[2]-a[2])]}return n[n.length-1][1]}class KT{constructor(e){this.container=e,this.software=/swiftshader|llvmpipe|software/i.test(YT()),this.renderer=new yT({antialias:!this.software,alpha:!1,powerPreference:"high-performance"}),this.basePixelRatio=Math.min(2,window.devicePixelRatio||1),this.renderer.setPixelRatio(this.basePixelRatio),this.renderer.setClearColor(15988216),e.appendChild(this.renderer.domElement),this.renderer.domElement.setAttribute("aria-label","3-D view of the rig"),this.renderer.domElement.dataset.testid="scene",this.camera=new ki(40,1,.05,100),this.camera.up.set(0,0,1),this.camera.position.set(5.2,-6.4,3.6),this.controls=new MT(this.camera,this.renderer.domElement),this.controls.target.set(0,0,1.4),this.controls.update(),this.controls.addEventListener("change",()=>this.requestRender()),this.scene.add(new _M(16777215,8425632,2.2));const t=new yM(16777215,1.4);t.position.set(3,-4,8),this.scene.add(t),this.scene.add(this.fixed),this.gizmo=new UT(this.camera,this.renderer.domElement),this.gizmo.setSize(.8),this.gizmo.addEventListener("change",()=>this.requestRender()),this.gizmo.addEventListener("dragging-changed",n=>{const r=n.value;this.controls.enabled=!r,this.onGhostDrag?.(r)}),this.gizmo.addEventListener("objectChange",()=>{if(this.settingGhost||!this.ghost)return;const n=this.ghost.group,r=n.quaternion,s=Cd(r.x,r.y,r.z,r.w),o=uv(s),a=(c,l)=>Math.round(c/l)*l;this.onGhostMove?.([a(n.position.x,1e-4),a(n.position.y,1e-4),a(n.position.z,1e-4),a(o[0],.01),a(o[1],.01),a(o[2],.01)].map(c=>Number(c.toFixed(4))))}),this.scene.add(this.gizmo.getHelper()),this.ro=new ResizeObserver(()=>this.resize()),this.ro.observe(e),this.resize()}container;renderer;scene=new JS;camera;controls;gizmo;rig=null;fixed=new ro;body=null;ghost=null;path=null;points=null;voxels=null;needs=!1;raf=0;ro;renders=0;software;basePixelRatio=1;scale=1;slow=0;fast=0;onGhostMove=null;onGhostDrag=null;settingGhost=!1;playing=!1;ghostShown=!1;dispose(){cancelAnimationFrame(this.raf),this.ro.disconnect(),this.gizmo.dispose(),this.controls.dispose(),this.renderer.dispose(),this.renderer.domElement.remove()}resize(){const e=Math.max(50,this.container.clientWidth),t=Math.max(50,this.container.clientHeight);this.renderer.setSize(e,t,!1),this.camera.aspect=e/t,this.camera.updateProjectionMatrix();for(const n of[this.body,this.ghost])n&&n.cables.material.resolution.set(e,t);this.renderNow()}frameTook(e){e>19?(this.slow++,this.fast=0):e<17.5&&(this.fast++,this.slow=0);let t=this.scale;this.slow>=6&&t>.5?(t=Math.max(.5,t*.8),this.slow=0):this.fast>=90&&t<1&&(t=Math.min(1,t*1.15),this.fast=0),t!==this.scale&&this.setScale(t)}setPlaying(e){if(this.playing!==e){if(this.playing=e,this.ghost){const t=!e&&this.ghostShown;this.ghost.group.visible=this.ghost.cables.visible=t}this.gizmo.getHelper().visible=!e,this.points&&(this.points.visible=!e),e||this.still(),this.requestRender()}}still(){this.slow=this.fast=0,this.scale!==1&&(this.setScale(1),this.renderNow())}get resolutionScale(){return this.scale}setScale(e){this.scale=e,this.renderer.setPixelRatio(this.basePixelRatio*e),this.resize()}requestRender(){this.needs||(this.needs=!0,this.raf=requestAnimationFrame(()=>{this.needs=!1,this.renderNow()}))}renderNow(){this.renderer.render(this.scene,this.camera),this.renders++}setRig(e){if(this.rig===e)return;this.rig=e,this.fixed.clear();const[t,n,r,s]=e.footprint(),o=Math.floor(t-.5),a=Math.ceil(n+.5),c=Math.floor(r-.5),l=Math.ceil(s+.5),h=[],d=[],f=(C,A,m)=>{const T=new ht(m);h.push(...C,...A),d.push(T.r,T.g,T.b,T.r,T.g,T.b)},p=e.floorZ;for(let C=o;C<=a;C++)f([C,c,p],[C,l,p],12831443);for(let C=c;C<=l;C++)f([o,C,p],[a,C,p],12831443);f([0,0,p+.001],[.5,0,p+.001],14034728),f([0,0,p+.001],[0,.5,p+.001],2924588),f([0,0,p],[0,0,p+.5],2062260);const _=new Set,b=[],g=[];for(const C of e.anchors){const A=C.map(m=>m.toFixed(4)).join(",");_.has(A)||(_.add(A),g.push(C),Math.abs(C[2]-e.ceilingZ)<1e-6&&b.push(C))}const v=(t+n)/2,S=(r+s)/2;b.sort((C,A)=>Math.atan2(C[1]-S,C[0]-v)-Math.atan2(A[1]-S,A[0]-v)),b.length>=3&&b.forEach((C,A)=>f(C,b[(A+1)%b.length],7042953));const M=new hn;M.setAttribute("position",new Mt(h,3)),M.setAttribute("color",new Mt(d,3)),this.fixed.add(new zu(M,new so({vertexColors:!0})));const E=new ku(new _c(.05,12,8),new Gu({color:3686733}),g.length);g.forEach((C,A)=>E.setMatrixAt(A,new yt().makeTranslation(C[0],C[1],C[2]))),this.fixed.add(E),this.body&&this.scene.remove(this.body.group,this.body.cables),this.ghost&&(this.gizmo.detach(),this.scene.remove(this.ghost.group,this.ghost.cables)),this.body=this.makeBody(e,!1),this.ghost=this.makeBody(e,!0),this.body.group.visible=this.body.cables.visible=!1,this.ghost.group.visible=this.ghost.cables.visible=!1,this.resize(),this.requestRender()}makeBody(e,t){const n=new ro,r=e.box,s=new Gu({color:t?5809919:10135480,transparent:t,opacity:t?.35:1,depthWrite:!t}),o=new nn(2*r.half_extents_m[0],2*r.half_extents_m[1],2*r.half_extents_m[2]);o.translate(r.center_m[0],r.center_m[1],r.center_m[2]);const a=new ze(o,s);n.add(a);const c=[],l=[],h=new ht(t?2060267:3752526),d=new ht(t?2060267:13574702),f=new ht(14715392),p=(O,D,F)=>{c.push(...O,...D),l.push(F.r,F.g,F.b,F.r,F.g,F.b)},_=new bm(o).getAttribute("position");for(let O=0;O<_.count;O+=2)p([_.getX(O),_.getY(O),_.getZ(O)],[_.getX(O+1),_.getY(O+1),_.getZ(O+1)],h);for(const O of e.attachments.filter(D=>D[2]<-1e-6))p([0,0,0],O,h);p([0,0,.02],[.45,0,.02],d),p([.45,0,.02],[.37,.05,.02],d),p([.45,0,.02],[.37,-.05,.02],d);const b=[];for(const O of e.attachments)Math.abs(O[2])<1e-6&&!b.some(D=>Math.hypot(D[0]-O[0],D[1]-O[1])<1e-6)&&b.push(O);b.sort((O,D)=>Math.atan2(O[1],O[0])-Math.atan2(D[1],D[0])),b.length>=3&&b.forEach((O,D)=>p(O,b[(D+1)%b.length],h));const[g,v,S]=e.riderPoint,M=.05;p([g-M,v,S],[g+M,v,S],f),p([g,v-M,S],[g,v+M,S],f),p([g,v,S-M],[g,v,S+M],f);const E=new hn;E.setAttribute("position",new Mt(c,3)),E.setAttribute("color",new Mt(l,3));const C=new zu(E,new so({vertexColors:!0}));n.add(C);const A=new F0;A.setPositions(new Float32Array(e.n*6)),A.setColors(new Float32Array(e.n*6).fill(.5));const m=new U0({linewidth:t?2:3.5,vertexColors:!0,transparent:t,opacity:t?.75:1,dashed:!1}),T=new qT(A,m);return T.frustumCulled=!1,this.scene.add(n,T),{group:n,cables:T,box:a,boxMat:s,edges:C}}placeBody(e,t,n,r,s,o,a,c=!1){const l=this.rig;e.group.position.set(t[0],t[1],t[2]);const h=r??hv(n);e.group.quaternion.set(h[0],h[1],h[2],h[3]);const d=l.attachmentsWorld(t,n),f=e.cables.geometry,p=f.getAttribute("instanceStart"),_=p.data.array,b=f.getAttribute("instanceColorStart"),g=b.data.array;for(let v=0;v<l.n;v++){const S=l.anchors[v],M=d[v];_.set([S[0],S[1],S[2],M[0],M[1],M[2]],6*v);const E=c?[.85,.2,.17]:$T(s?s[v]:null,o,a);g.set([E[0],E[1],E[2],E[0],E[1],E[2]],6*v)}p.data.needsUpdate=!0,b.data.needsUpdate=!0,e.group.visible=e.cables.visible=!0}setGhost(e,t,n,r,s,o){if(!this.rig||!this.ghost)return;const a=this.ghost;if(this.ghostShown=!!e,!e){a.group.visible=a.cables.visible=!1,this.gizmo.detach(),this.requestRender();return}this.settingGhost=!0;const c=Ug(e[3],e[4],e[5]);this.placeBody(a,e,c,null,t,r,s),this.playing&&(a.group.visible=a.cables.visible=!1),a.boxMat.color.set(n===!1?14234667:5809919);const l=a.edges.material;l.vertexColors!==(n!==!1)&&(l.vertexColors=n!==!1,l.needsUpdate=!0),l.color.set(n===!1?13574702:16777215),o?this.gizmo.object!==a.group&&this.gizmo.attach(a.group):this.gizmo.detach(),this.settingGhost=!1,this.requestRender()}setTrackPose(e,t,n,r=0,s=1,o=!0){if(!(!this.rig||!this.body)){if(!e||!t)this.body.group.visible=this.body.cables.visible=!1;else{const a=Cd(t[0],t[1],t[2],t[3]);this.placeBody(this.body,e,a,[t[0],t[1],t[2],t[3]],n??null,r,s)}o?this.renderNow():this.requestRender()}}setGizmoMode(e){this.gizmo.setMode(e),this.gizmo.setSpace(e==="rotate"?"local":"world"),this.requestRender()}setPath(e,t,n){if(this.path&&(this.scene.remove(this.path),this.path.geometry.dispose(),this.path=null),e&&e.length>=6){const r=new hn;r.setAttribute("position",new Ci(e,3)),this.path=new tr(r,new so({color:8540383,transparent:!0,opacity:.6})),this.scene.add(this.path)}if(this.points&&(this.scene.remove(this.points),this.points.geometry.dispose(),this.points=null),t.length){const r=new hn,s=new Float32Array(t.length*3),o=new Float32Array(t.length*3);t.forEach((a,c)=>{s.set([a[0],a[1],a[2]],3*c),o.set(c===n?[.9,.5,0]:[.12,.43,.92],3*c)}),r.setAttribute("position",new Ci(s,3)),r.setAttribute("color",new Ci(o,3)),this.points=new cM(r,new p0({size:7,sizeAttenuation:!1,vertexColors:!0})),this.points.visible=!this.playing,this.scene.add(this.points)}this.requestRender()}setWorkspace(e){if(this.voxels&&(this.scene.remove(this.voxels),this.voxels=null),!e){this.requestRender();return}const[t,n,r]=e.grid,s=e.bounds.map((a,c)=>(a[1]-a[0])/e.grid[c]),o=(a,c)=>e.bounds[c][0]+(a+.5)*s[c];if(e.feasible){const a=e.feasible,c=(_,b,g)=>_<0||b<0||g<0||_>=t||b>=n||g>=r?0:a[(_*n+b)*r+g],l=[];for(let _=0;_<t;_++)for(let b=0;b<n;b++)for(let g=0;g<r;g++)c(_,b,g)&&(c(_-1,b,g)&&c(_+1,b,g)&&c(_,b-1,g)&&c(_,b+1,g)&&c(_,b,g-1)&&c(_,b,g+1)||l.push([o(_,0),o(b,1),o(g,2)]));const h=new nn(s[0]*.92,s[1]*.92,s[2]*.92),d=new Gu({color:3126179,transparent:!0,opacity:.18,depthWrite:!1}),f=new ku(h,d,Math.max(1,l.length)),p=new yt;l.forEach((_,b)=>{p.makeTranslation(_[0],_[1],_[2]),f.setMatrixAt(b,p)}),f.count=l.length,f.instanceMatrix.needsUpdate=!0,this.voxels=f}else if(e.extent){const a=e.extent,c=new nn(a[0][1]-a[0][0]+s[0],a[1][1]-a[1][0]+s[1],a[2][1]-a[2][0]+s[2]),l=new zu(new bm(c),new so({color:3126179}));l.position.set((a[0][0]+a[0][1])/2,(a[1][0]+a[1][1])/2,(a[2][0]+a[2][1])/2),this.voxels=l}this.voxels&&this.scene.add(this.voxels),this.requestRender()}get voxelCount(){return this.voxels instanceof ku?this.voxels.count:this.voxels?1:0}frame(){if(!this.rig)return;const[e,t,n,r]=this.rig.footprint(),s=new X((e+t)/2,(n+r)/2,(this.rig.floorZ+this.rig.ceilingZ)/2),o=Math.max(t-e,r-n,this.rig.ceilingZ-this.rig.floorZ);this.controls.target.copy(s),this.camera.position.set(s.x+1.1*o,s.y-1.35*o,s.z+.55*o),this.controls.update(),this.requestRender()}}function ZT(i,e){const t=atob(i),n=new Uint8Array(e);for(let r=0;r<e;r++)n[r]=t.charCodeAt(r>>3)>>7-(r&7)&1;return n}function mg(i){const e=i.report;if(!e?.bounds_m||!e.grid)return null;const t=e.grid[0]*e.grid[1]*e.grid[2];return{bounds:e.bounds_m,grid:e.grid,feasible:e.feasible_mask?.data?ZT(e.feasible_mask.data,t):null,extent:e.feasible_extent_m??null}}function O0(i){const e=si(null),t=si(null),[n,r]=vt("translate"),s=si(i);s.current=i,un(()=>{const f=new KT(e.current);t.current=f,f.onGhostMove=_=>s.current.onGhostMove?.(_),f.onGhostDrag=_=>s.current.onGhostDrag?.(_),i.onScene(f),window.__vssScene=f;const p=_=>{const b=_.target;b&&(b.tagName==="INPUT"||b.tagName==="TEXTAREA"||b.tagName==="SELECT")||_.ctrlKey||_.metaKey||_.altKey||(_.key==="w"||_.key==="W"?r("translate"):_.key==="e"||_.key==="E"?r("rotate"):(_.key==="f"||_.key==="F")&&f.frame())};return addEventListener("keydown",p),()=>{removeEventListener("keydown",p),i.onScene(null),f.dispose(),t.current=null}},[]),un(()=>{i.rig&&(t.current?.setRig(i.rig),t.current?.frame())},[i.rig]),un(()=>{t.current?.setGizmoMode(n)},[n]);const o=i.ghost,a=o.statics,c=i.rig?.limits,l=c?.tension_min_N??0,h=c?.tension_max_N??1;un(()=>{const f=t.current;if(!f||!i.rig)return;const p=a&&o.pose&&a.pose.every((_,b)=>Math.abs(_-o.pose[b])<1e-9);f.setGhost(o.pose,p?a.tensions:null,p?a.feasible:null,l,h,o.editable)});const d=a&&!a.feasible;return R("div",{class:"card",style:{height:"100%"},children:[R("div",{ref:e,style:{position:"absolute",inset:0}}),R("div",{class:"overlay tl row",style:{gap:"4px"},children:[R("button",{class:`small ${n==="translate"?"primary":""}`,onClick:()=>r("translate"),title:"Gizmo: move (W)",children:["Move ",R("kbd",{children:"W"})]}),R("button",{class:`small ${n==="rotate"?"primary":""}`,onClick:()=>r("rotate"),title:"Gizmo: rotate (E)",children:["Rotate ",R("kbd",{children:"E"})]}),R("button",{class:"small",onClick:()=>t.current?.frame(),title:"Frame the rig (F)",children:["Frame ",R("kbd",{children:"F"})]})]}),o.pose&&R("div",{class:`overlay tr readout ${d?"infeasible":""}`,"data-testid":"readout","data-feasible":a?String(a.feasible):"",children:[R("div",{class:"row",children:[R("b",{children:o.label}),R("span",{class:"spacer"}),o.pending&&R("span",{class:"muted",children:"…"})]}),a?R(or,{children:[R("div",{class:a.feasible?"ok":"bad","data-testid":"margin",children:a.feasible?`Static tension margin ${a.margin.toFixed(1)} N (needs ${a.required} N)`:a.lengthsInRange?`Outside the feasible workspace: margin ${a.margin.toFixed(1)} N < ${a.required} N`:"Outside the feasible workspace: a cable length is out of range"}),R("table",{children:[R("thead",{children:R("tr",{children:[R("td",{class:"muted",children:"cable"}),R("td",{class:"muted",children:"length m"}),R("td",{class:"muted",children:"tension N"})]})}),R("tbody",{children:a.lengths.map((f,p)=>R("tr",{children:[R("td",{children:p+1}),R("td",{class:c&&(c.length_min_m!==null&&f<c.length_min_m||c.length_max_m!==null&&f>c.length_max_m)?"bad":"",children:f.toFixed(4)}),R("td",{class:a.tensions[p]<l||a.tensions[p]>h?"bad":"",children:a.tensions[p].toFixed(1)})]},p))})]})]}):R("div",{class:"muted",children:"computing statics…"}),o.editable&&R("div",{class:"muted",style:{marginTop:"4px"},children:"drag the gizmo to move the keyframe"})]}),R("div",{class:"overlay bl",children:[i.trackInfo,R("div",{children:[R("span",{class:"legend-bar"})," ",R("span",{class:"muted",children:["tension ",l.toFixed(0)," … ",h.toFixed(0)," N"]})," ",R("span",{class:"swatch",style:{background:"#e61ad9"}}),R("span",{class:"muted",children:"out of range"})]})]}),R(jT,{api:i.api,rigRef:i.rigRef,scene:t,orientation:o.pose?o.pose.slice(3):[0,0,0],margin:i.defaultMargin})]})}function jT({api:i,rigRef:e,scene:t,orientation:n,margin:r}){const[s,o]=vt(!1),[a,c]=vt("24"),[l,h]=vt("0"),[d,f]=vt(null),[p,_]=vt(""),[b,g]=vt(!1),[v,S]=vt(null),M=async()=>{_(""),f(null);try{const C={grid:Number(a),accel_m_s2:Number(l),margin_N:r,orientation_deg:n.map(O=>Math.round(O*100)/100)},A=await i.workspace(e,C),m=await i.waitJob(A.data.id,f);if(f(m),m.state!=="succeeded"){_(m.error?.message??m.state);return}const T=mg(m);if(t.current?.setWorkspace(T),g(!0),m.plot_url){const O=await fetch(m.plot_url,{headers:i.headers()});O.ok&&S(URL.createObjectURL(await O.blob()))}}catch(C){_(C.message)}},E=d?.report;return R("div",{class:"overlay br",style:{maxWidth:"320px"},children:s?R("div",{children:[R("div",{class:"row",children:[R("b",{children:"Workspace map"}),R("span",{class:"spacer"}),R("button",{class:"small",onClick:()=>o(!1),children:"×"})]}),R("div",{class:"muted",children:["at α β γ = ",n.map(C=>C.toFixed(1)).join(", "),"° (the selected keyframe's), margin ",r," N"]}),R("div",{class:"row",children:[R("label",{children:["grid ",R("input",{type:"text","aria-label":"workspace grid",style:{width:"44px"},value:a,onInput:C=>c(C.target.value)})]}),R("label",{children:["|a| ≤ ",R("input",{type:"text","aria-label":"workspace acceleration",style:{width:"44px"},value:l,onInput:C=>h(C.target.value)})," m/s²"]}),R("button",{class:"small primary",onClick:M,disabled:!!d&&(d.state==="queued"||d.state==="running"),children:"Map"})]}),d&&(d.state==="queued"||d.state==="running")&&R("div",{children:[R("progress",{max:1,value:d.progress})," ",R("span",{class:"mono",children:d.stage})]}),d?.state==="succeeded"&&E&&R("div",{children:[R("div",{children:[E.volume_m3?.toFixed(2)," m³ feasible (",((E.feasible_fraction??0)*100).toFixed(0)," % of the box)",E.feasible_mask?"":" · extent only (no cell mask in this job)"]}),R("label",{children:[R("input",{type:"checkbox",checked:b,onChange:C=>{const A=C.target.checked;g(A),t.current?.setWorkspace(A?mg(d):null)}})," show in 3-D"]}),v&&R(or,{children:[" · ",R("a",{href:v,target:"_blank",rel:"noreferrer",children:"slices (PNG)"})]})]}),p&&R("div",{class:"bad",children:p})]}):R("button",{class:"small",onClick:()=>o(!0),children:"Workspace…"})})}function JT({store:i,rigs:e}){const t=i.doc,n=t.planning??{},r=i.clientErrors.concat(i.serverErrors),s=c=>r.some(l=>l.loc===c||l.loc.startsWith(c+".")),o=c=>c.trim()===""?void 0:Number(c),a=(c,l)=>i.edit(h=>{const d={...h.planning??{}};l===void 0||l===""||Number.isNaN(l)?delete d[c]:d[c]=l,h.planning=d,Object.keys(d).length||delete h.planning},`planning:${c}`);return R("div",{class:"settings scroll",children:[R("label",{children:["Name",R("input",{type:"text","aria-label":"name",class:s("name")?"invalid":"",value:t.name,onInput:c=>i.edit(l=>{l.name=c.target.value},"name")})]}),R("label",{children:["Description",R("input",{type:"text","aria-label":"description",value:t.description??"",onInput:c=>i.edit(l=>{const h=c.target.value;h?l.description=h:delete l.description},"description")})]}),R("label",{children:["Rig",R("select",{"aria-label":"rig",value:t.rig??"williams2007",onChange:c=>i.edit(l=>{l.rig=c.target.value}),children:[e.map(c=>R("option",{value:c.builtin?c.name:c.id,children:[c.name,c.builtin?" (built-in)":""]},c.id)),!e.some(c=>c.name===t.rig||c.id===t.rig)&&R("option",{value:t.rig,children:t.rig})]})]}),R("label",{children:["Output rate [Hz]",R("input",{type:"text","aria-label":"output_rate_hz",class:s("output_rate_hz")?"invalid":"",value:String(t.output_rate_hz??1e3),onInput:c=>{const l=o(c.target.value);l!==void 0&&Number.isFinite(l)&&i.edit(h=>{h.output_rate_hz=l},"rate")}})]}),R("label",{children:["From home",R("input",{type:"checkbox","aria-label":"transitions.from_home",checked:!!t.transitions?.from_home,onChange:c=>i.edit(l=>{l.transitions={...l.transitions??{},from_home:c.target.checked}})})]}),R("label",{children:["To home",R("input",{type:"checkbox","aria-label":"transitions.to_home",checked:!!t.transitions?.to_home,onChange:c=>i.edit(l=>{l.transitions={...l.transitions??{},to_home:c.target.checked}})})]}),R("h3",{style:{marginTop:"12px"},children:"Planning"}),R("label",{children:["Tension margin [N]",R("input",{type:"text","aria-label":"planning.tension_margin_N",class:s("planning.tension_margin_N")?"invalid":"",placeholder:"5",value:n.tension_margin_N===void 0?"":String(n.tension_margin_N),onInput:c=>a("tension_margin_N",o(c.target.value))})]}),R("label",{children:["Limit fraction",R("input",{type:"text","aria-label":"planning.limit_fraction",class:s("planning.limit_fraction")?"invalid":"",placeholder:"0.99",value:n.limit_fraction===void 0?"":String(n.limit_fraction),onInput:c=>a("limit_fraction",o(c.target.value))})]}),R("label",{children:["Jerk fraction",R("input",{type:"text","aria-label":"planning.jerk_fraction",class:s("planning.jerk_fraction")?"invalid":"",placeholder:"0.97",value:n.jerk_fraction===void 0?"":String(n.jerk_fraction),onInput:c=>a("jerk_fraction",o(c.target.value))})]}),R("label",{children:["Stretch infeasible",R("input",{type:"checkbox","aria-label":"planning.stretch_infeasible",checked:!!n.stretch_infeasible,onChange:c=>a("stretch_infeasible",c.target.checked||void 0)})]}),r.filter(c=>!c.loc.startsWith("keyframes")).map(c=>R("div",{class:"bad",role:"alert",children:[c.loc,": ",c.msg]},c.loc+c.msg)),R("p",{class:"muted",children:"Limits and safety overrides: edit them in the Source tab (same keys as the rig file; a ride may only tighten safety)."})]})}function QT({store:i}){const[e,t]=vt("yaml"),[n,r]=vt(()=>Tl(i.doc,"yaml")),[s,o]=vt(null),a=si(Un(i.doc)),c=si(!1);un(()=>{const f=Un(i.doc);f!==a.current&&!c.current&&(a.current=f,r(Tl(i.doc,e)),o(null))});const l=f=>{t(f),a.current=Un(i.doc),r(Tl(i.doc,f)),o(null)},h=f=>{r(f);try{const p=Wl(f,e);o(null),a.current=Un(p),i.replaceDoc(p,"source")}catch(p){o({msg:p.message,line:p instanceof ha?p.line:null})}},d=i.clientErrors;return R("div",{style:{display:"flex",flexDirection:"column",flex:1,minHeight:0},children:[R("div",{class:"row",style:{marginBottom:"6px"},children:[R("span",{class:"muted",children:"Format"}),R("button",{class:`small ${e==="yaml"?"primary":""}`,onClick:()=>l("yaml"),children:"YAML"}),R("button",{class:`small ${e==="json"?"primary":""}`,onClick:()=>l("json"),children:"JSON"}),R("span",{class:"spacer"}),R("span",{class:"muted",children:"edits apply as soon as the text parses"})]}),R("textarea",{class:`source ${s?"invalid":""}`,"aria-label":"Ride source",spellcheck:!1,value:n,onFocus:()=>{c.current=!0},onBlur:()=>{c.current=!1,i.history.seal()},onInput:f=>h(f.target.value)}),s&&R("div",{class:"bad",role:"alert",children:[s.line?`line ${s.line}: `:"",s.msg]}),!s&&d.length>0&&R("div",{class:"bad",role:"alert",children:d.slice(0,5).map(f=>R("div",{children:[f.loc,": ",f.msg]},f.loc+f.msg))})]})}const gg={authored:"var(--authored)",planned:"var(--planned)",ptp:"var(--ptp)",hold:"var(--hold)",motion:"var(--motion)"},Qu={authored:"authored",planned:"planned (jerk-limited)",ptp:"PTP",hold:"hold",motion:"canned motion"},_g=78,$o=8,eh=8,us=36,hs=12,Qs=22;function eA(i){const e=i/10,n=[.1,.2,.5,1,2,5,10,15,30,60,120,300].find(s=>s>=e)??600,r=[];for(let s=0;s<=i+1e-9;s+=n)r.push(Math.round(s*1e3)/1e3);return r}function tA({store:i,playback:e,data:t,hasTrack:n}){const r=si(null),s=si(null),[o,a]=vt(800),[c,l]=vt(null),h=Math.max(t.duration,e.duration,1)*1.02,d=M=>$o+M/h*(o-$o-eh),f=M=>Math.max(0,(M-$o)/(o-$o-eh)*h);un(()=>{const M=r.current,E=new ResizeObserver(()=>a(M.clientWidth||800));return E.observe(M),()=>E.disconnect()},[]),un(()=>e.onTick(M=>{if(e.playing&&e.frames%4!==1)return;const E=s.current;if(E){const C=d(M);E.setAttribute("x1",String(C)),E.setAttribute("x2",String(C))}}),[e,o,h]);const p=M=>{const E=r.current.getBoundingClientRect();return M.clientX-E.left},_=(M,E)=>{M.stopPropagation(),i.select(E.index),E.timed&&(M.currentTarget.setPointerCapture(M.pointerId),l({index:E.index,t:E.time}))},b=M=>{if(!c)return;const E=Math.round(f(p(M))*100)/100;l({...c,t:E}),i.edit(C=>{const A=C.keyframes[c.index];A.t=E},`timeline:${c.index}`)},g=()=>{c&&(l(null),i.history.seal())},v=i.selected,S=d(e.time);return R("div",{class:"timeline",children:[R("svg",{ref:r,height:_g,role:"img","aria-label":"Timeline","data-planned":String(t.planned),onPointerDown:M=>{n&&e.seek(f(p(M)))},onPointerMove:M=>b(M),onPointerUp:g,onPointerCancel:g,children:[eA(h).map(M=>R("g",{children:[R("line",{x1:d(M),x2:d(M),y1:us+hs+2,y2:us+hs+7,stroke:"#9aa4b2"}),R("text",{x:d(M),y:_g-6,"font-size":"10","text-anchor":"middle",fill:"#5d6878",children:[M,"s"]})]},M)),R("line",{x1:$o,x2:o-eh,y1:us+hs/2,y2:us+hs/2,stroke:"#e1e5ea","stroke-width":"2"}),t.segments.map((M,E)=>R("rect",{class:`seg seg-${M.cls}`,x:d(M.start),y:M.cls==="hold"?us+2:us,width:Math.max(1.5,d(M.end)-d(M.start)),height:M.cls==="hold"?hs-4:hs,rx:"2",fill:gg[M.cls],opacity:t.planned?.9:.45,children:R("title",{children:`${Qu[M.cls]}${M.segment!==null?` · segment ${M.segment}`:""} · keyframes ${M.keyframes.join(", ")} · ${M.start.toFixed(2)}–${M.end.toFixed(2)} s`})},`s${E}`)),t.items.map(M=>{const E=c&&c.index===M.index?c.t:M.time,C=d(E),A=v===M.index?7:5;return R("g",{class:`marker ${M.timed?"timed":""}`,"data-index":M.index,"data-time":E.toFixed(3),onPointerDown:m=>_(m,M),children:[R("rect",{x:C-8,y:Qs-10,width:"16",height:"20",fill:"transparent"}),R("path",{d:`M ${C} ${Qs-A} L ${C+A} ${Qs} L ${C} ${Qs+A} L ${C-A} ${Qs} Z`,fill:M.estimated?"#fff":v===M.index?"#e08a00":"#1f6feb",stroke:v===M.index?"#b35900":"#1f6feb","stroke-width":"1.5","stroke-dasharray":M.estimated?"2 2":void 0}),R("text",{x:C,y:Qs-10,"font-size":"9","text-anchor":"middle",fill:"#5d6878",children:M.index}),R("title",{children:`keyframe ${M.index} at ${E.toFixed(2)} s${M.timed?" (authored t: drag to retime)":M.estimated?" (estimated: compile for the planned time)":" (planned)"}`})]},`k${M.index}`)}),R("line",{ref:s,x1:S,x2:S,y1:4,y2:us+hs+4,stroke:"#d9342b","stroke-width":"1.5",visibility:n?"visible":"hidden"})]}),R("div",{class:"row muted",style:{fontSize:"11px"},children:[Object.keys(Qu).map(M=>R("span",{children:[R("span",{class:"swatch",style:{background:gg[M]}}),Qu[M]]},M)),R("span",{class:"spacer"}),R("span",{children:t.planned?"planned times of the compiled track":"estimated times (compile for the planned ones)"})]})]})}let ra=[],nA=1;const rc=new Set;function Zr(i,e=3500){const t=nA++;ra=[...ra,{id:t,text:i}],rc.forEach(n=>n()),setTimeout(()=>{ra=ra.filter(n=>n.id!==t),rc.forEach(n=>n())},e)}function vg(){const[,i]=vt(0);return un(()=>{const e=()=>i(t=>t+1);return rc.add(e),()=>{rc.delete(e)}},[]),R("div",{class:"toasts","aria-live":"polite",children:ra.map(e=>R("div",{class:"toast",children:e.text},e.id))})}function iA({api:i,id:e,schema:t}){const n=Xr(()=>new Av(i,e,t),[i,e,t]),r=Xr(()=>new Cv,[n]),s=Xr(()=>new Fg(i),[i]),o=Xr(()=>new Pv(i),[i]);Zo(n),Zo(r),Zo(s),Zo(o);const[a,c]=vt("table"),[l,h]=vt([]),[d,f]=vt(""),p=si(null),_=si(null),b=si(null),g=si(null),v=si(null),S=si(!1);un(()=>(n.load().catch(Z=>f(Z.message)),i.listRigs().then(Z=>h(Z.data)).catch(()=>{}),window.__vss={store:n,playback:r,probe:s,plots:()=>b.current,scene:()=>p.current},()=>{r.pause(),n.dispose()}),[n]);const M=n.doc,E=M.rig??"williams2007",C=Number(M.planning?.tension_margin_N??5),A=n.selected,m=A!==null?M.keyframes[A]:void 0,T=m?en(m)?Gl(M.keyframes,A-1):m.pose:null,O=T?T.join(","):"";un(()=>r.subscribe(()=>p.current?.setPlaying(r.playing)),[r]),un(()=>{s.request(E,T&&T.every(Number.isFinite)?T:null,C)},[O,E,C]);const D=n.track;un(()=>{if(!D||!_.current)return;const Z=performance.now();b.current?.destroy();const ie=b.current=new zy(_.current);ie.onSeek=me=>r.seek(me),ie.onHover=me=>{r.playing||V(D,me??r.time)},ie.set(rA(D),D.track.t[D.track.n-1]??0),r.setDuration(D.track.t[D.track.n-1]??0);const de=D.track,he=Math.max(1,Math.ceil(de.n/1200)),ae=Math.ceil(de.n/he),_e=new Float32Array(ae*3);for(let me=0;me<ae;me++){const Me=Math.min(de.n-1,me*he);_e[3*me]=de.pos[0][Me],_e[3*me+1]=de.pos[1][Me],_e[3*me+2]=de.pos[2][Me]}F.current=_e,r.seek(Math.min(r.time,r.duration)),D.timings.ready_ms+=performance.now()-Z,window.__vss={...window.__vss??{},plotsReadyAt:performance.now(),plotsMs:performance.now()-Z},requestAnimationFrame(()=>requestAnimationFrame(()=>{window.__vss={...window.__vss??{},plotsDrawnAt:performance.now()}}));const xe=()=>ie.resize();return addEventListener("resize",xe),()=>removeEventListener("resize",xe)},[D]);const F=si(null);un(()=>{const Z=M.keyframes.filter(de=>!en(de)).map(de=>de.pose),ie=A!==null&&m&&!en(m)?M.keyframes.slice(0,A).filter(de=>!en(de)).length:null;p.current?.setPath(D?F.current:null,Z,ie)});const V=(Z,ie)=>{const de=p.current;if(!de)return;const he=Z.track,ae=lh(he,ie),_e=new Array(he.nCables);for(let me=0;me<he.nCables;me++)_e[me]=he.tension[me][ae];const xe=Z.limits;de.setTrackPose([he.pos[0][ae],he.pos[1][ae],he.pos[2][ae]],[he.quat[0][ae],he.quat[1][ae],he.quat[2][ae],he.quat[3][ae]],_e,xe.tension_min_N??0,xe.tension_max_N??1,!0)};un(()=>r.onTick(Z=>{const ie=r.playing,de=ie?r.frames%4:-1;ie&&r.lastFrameMs>0&&p.current?.frameTook(r.lastFrameMs),n.track&&(V(n.track,Z),(de===0||de<0)&&b.current?.movePlayheads(Z),(de===2||de<0)&&b.current?.moveCursor(Z)),(de===3||de<0)&&(g.current&&(g.current.textContent=`${Z.toFixed(3)} / ${r.duration.toFixed(3)} s`),v.current&&document.activeElement!==v.current&&(v.current.value=String(Z)))}),[r,n]);const J=Xr(()=>{const Z=n.plannedSegments;return Z&&D?{...Ld(M,Z,(de,he,ae)=>{const _e=M.keyframes[de];return en(_e)?null:Ov(D.track,_e.pose,he,ae)}),planned:!0}:Z?{...Ld(M,Z),planned:!0}:{...xv(M,n.rig?.homePose),planned:!1}},[n.version,D]);un(()=>{const Z=ie=>{const de=ie.ctrlKey||ie.metaKey,he=ie.key;if(de&&(he==="z"||he==="Z")&&!ie.shiftKey){ie.preventDefault(),n.undo();return}if(de&&((he==="z"||he==="Z")&&ie.shiftKey||he==="y"||he==="Y")){ie.preventDefault(),n.redo();return}if(de&&(he==="s"||he==="S")){ie.preventDefault(),n.save().then(me=>me&&Zr("Saved"));return}if(de&&he==="Enter"){ie.preventDefault(),n.compile();return}const ae=ie.target;if(ae&&(ae.tagName==="INPUT"||ae.tagName==="TEXTAREA"||ae.tagName==="SELECT"||ae.isContentEditable)||de)return;const _e=n.doc.keyframes.length,xe=n.selected;if(he===" ")ie.preventDefault(),r.toggle();else if(he==="ArrowLeft"||he==="ArrowRight")ie.preventDefault(),r.seek(r.time+(he==="ArrowLeft"?-1:1)*(ie.shiftKey?1:.1));else if(he==="Home")ie.preventDefault(),r.seek(0);else if(he==="End")ie.preventDefault(),r.seek(r.duration);else if(ie.altKey&&(he==="ArrowUp"||he==="ArrowDown")&&xe!==null){ie.preventDefault();const me=xe+(he==="ArrowUp"?-1:1);me>=0&&me<_e&&(n.edit(Me=>{const[ke]=Me.keyframes.splice(xe,1);Me.keyframes.splice(me,0,ke)}),n.select(me))}else if(he==="ArrowUp"||he==="k"||he==="K")ie.preventDefault(),n.select(xe===null?0:Math.max(0,xe-1));else if(he==="ArrowDown"||he==="j"||he==="J")ie.preventDefault(),n.select(xe===null?0:Math.min(_e-1,xe+1));else if((he==="Delete"||he==="Backspace")&&xe!==null&&_e>1)ie.preventDefault(),n.edit(me=>{me.keyframes.splice(xe,1)}),n.select(Math.min(xe,_e-2));else if((he==="Insert"||he==="n"||he==="N")&&_e>0){ie.preventDefault();const me=xe??_e-1;n.edit(Me=>{const ke=Gl(Me.keyframes,me);Me.keyframes.splice(me+1,0,{pose:[Math.round((ke[0]+.1)*1e4)/1e4,ke[1],ke[2],ke[3],ke[4],ke[5]]})}),n.select(me+1)}};return addEventListener("keydown",Z),()=>removeEventListener("keydown",Z)},[n,r]);const k=async()=>{const Z=await ch(".yaml,.yml,.json");if(Z)try{n.replaceDoc(Wl(Z.text)),Zr(`Imported ${Z.name} (undo with Ctrl+Z; not saved yet)`)}catch(ie){n.banner={kind:"error",text:`${Z.name}: ${ie instanceof ha&&ie.line?`line ${ie.line}: `:""}${ie.message}`},n.emit()}},q=Z=>Bv(`${M.name||"ride"}.${Z}`,Tl(M,Z),Z==="json"?"application/json":"application/yaml"),re=Z=>{const ie=n.selected;ie===null||en(n.doc.keyframes[ie])||n.edit(de=>{de.keyframes[ie].pose=Z},`gizmo:${ie}`)};if(d)return R("div",{class:"card",children:[R("div",{class:"banner error",role:"alert",children:["Could not open the ride: ",d]}),R("a",{href:"#/",children:"Back to the library"})]});const $=n.compileState,se=$.phase==="saving"||$.phase==="queued"||$.phase==="running",ne=n.clientErrors.length;return R("div",{class:"editor",children:[R("div",{class:"toolbar",children:[R("button",{class:"small",onClick:()=>Fl("#/"),children:"← Library"}),R("span",{class:"name","data-testid":"ride-name",children:M.name||"…"}),R("span",{class:"muted",children:["revision ",n.revision||"…"]}),n.dirty&&R("span",{class:"dirty","data-testid":"dirty",children:"● unsaved changes (kept as a draft in this browser)"}),ne>0&&R("span",{class:"bad",children:[ne," error",ne>1?"s":""]}),R("span",{class:"spacer"}),R("button",{onClick:()=>n.undo(),disabled:!n.history.canUndo,title:"Undo (Ctrl+Z)",children:"Undo"}),R("button",{onClick:()=>n.redo(),disabled:!n.history.canRedo,title:"Redo (Ctrl+Shift+Z)",children:"Redo"}),R("button",{onClick:k,title:"Replace the document with a ride file (undoable)",children:"Import…"}),R("button",{onClick:()=>q("yaml"),children:"Export YAML"}),R("button",{onClick:()=>q("json"),children:"Export JSON"}),R("button",{onClick:()=>{n.save().then(Z=>Z&&Zr("Saved"))},disabled:n.saving||!n.dirty&&!n.conflict,title:"Save (Ctrl+S)",children:n.saving?"Saving…":"Save"}),R("button",{class:"primary",onClick:()=>{n.compile()},disabled:se,title:"Save if needed, then compile (Ctrl+Enter)",children:"Compile"}),R("div",{style:{flexBasis:"100%",height:0}}),R("div",{style:{flex:1},children:[n.conflict&&R("div",{class:"banner conflict",role:"alert","data-testid":"conflict",children:[R("span",{children:n.conflict.message}),R("span",{class:"spacer"}),R("button",{class:"small primary",onClick:()=>{n.reload()},children:"Reload (discard my changes)"}),R("button",{class:"small",onClick:()=>{n.conflict=null,n.emit()},children:"Keep editing"})]}),n.draft&&R("div",{class:"banner info","data-testid":"draft",children:[R("span",{children:["An unsaved draft of this ride from ",new Date(n.draft.savedAt).toLocaleString()," is kept in this browser",n.draft.baseRevision!==n.revision?` (it was based on revision ${n.draft.baseRevision}; the ride is now at ${n.revision})`:"","."]}),R("span",{class:"spacer"}),R("button",{class:"small primary",onClick:()=>n.restoreDraft(),children:"Restore draft"}),R("button",{class:"small",onClick:()=>n.discardDraft(),children:"Discard"})]}),n.banner&&R("div",{class:`banner ${n.banner.kind}`,role:n.banner.kind==="error"?"alert":"status","data-testid":"banner",children:[R("span",{children:n.banner.text}),R("span",{class:"spacer"}),R("button",{class:"small",onClick:()=>{n.banner=null,n.emit()},children:"×"})]}),n.rigError&&R("div",{class:"banner error",children:n.rigError})]})]}),R("div",{class:"left",children:R("div",{class:"card",children:[R("div",{class:"tabs",role:"tablist",children:[R("button",{role:"tab",class:a==="table"?"active":"",onClick:()=>c("table"),children:"Keyframes"}),R("button",{role:"tab",class:a==="source"?"active":"",onClick:()=>c("source"),children:"Source"}),R("button",{role:"tab",class:a==="settings"?"active":"",onClick:()=>c("settings"),children:"Ride settings"})]}),a==="table"&&R(Gv,{store:n,feas:o,margin:C}),a==="source"&&R(QT,{store:n}),a==="settings"&&R(JT,{store:n,rigs:l})]})}),R("div",{class:"view3d",children:R(O0,{api:i,rig:n.rig,rigRef:E,defaultMargin:C,ghost:{pose:T,editable:!!m&&!en(m),statics:s.result,pending:s.pending,label:A===null?"":m&&en(m)?`Motion ${A}: starts here`:`Keyframe ${A}`},onScene:Z=>{p.current=Z,Z&&n.track&&V(n.track,r.time)},onGhostMove:re,onGhostDrag:Z=>{S.current=Z,Z||n.history.seal()},trackInfo:D?R("div",{class:"muted",children:["track r",D.revision," at the playhead · ghost: selected keyframe"]}):R("div",{class:"muted",children:"compile to play the track"})})}),R("section",{class:"card timeline-card","aria-label":"Timeline and playback",children:[R(tA,{store:n,playback:r,data:J,hasTrack:!!D}),R("div",{class:"transport",children:[R("button",{class:"small",onClick:()=>r.toggle(),disabled:!D,"aria-label":r.playing?"Pause":"Play",title:"Play / pause (Space)",children:r.playing?"❚❚ Pause":"▶ Play"}),R("input",{ref:v,type:"range","aria-label":"Scrub",min:0,max:r.duration||1,step:.001,disabled:!D,onInput:Z=>r.seek(Number(Z.target.value))}),R("span",{ref:g,class:"mono","data-testid":"time",children:[r.time.toFixed(3)," / ",r.duration.toFixed(3)," s"]}),R("select",{"aria-label":"Playback speed",value:String(r.speed),onChange:Z=>{r.speed=Number(Z.target.value),r.emit()},children:[.1,.25,.5,1,2,4].map(Z=>R("option",{value:String(Z),children:[Z,"×"]},Z))})]})]}),R(kv,{store:n}),R("section",{class:"card plots-card","aria-label":"Plots",children:[R("div",{class:"row",children:[R("h2",{style:{margin:0},children:"Plots"}),R("span",{class:"muted",children:"drag to zoom · double-click to reset · click to seek · min/max-decimated to the pixel width from the full-rate track"})]}),!D&&R("p",{class:"muted",children:n.trackLoading?"Loading the track…":"Compile to plot the cable lengths, speeds, tensions, rider G and MSDV."}),R("div",{class:"plots",ref:_,"data-testid":"plots"})]})]})}function rA(i){const e=i.track,t=i.limits,n=JSON.parse(e.meta.cable_names??"null")??Array.from({length:e.nCables},(l,h)=>`cable_${h+1}`),r="#cf222e",s=(l,h,d=r)=>typeof l=="number"?[{value:l,label:h,color:d}]:[],o=i.rig.doc.safety?.envelope??{},a=[];["x","y","z"].forEach((l,h)=>{const d=o[l];if(d)for(const f of["max","min"])for(const[p,_]of d[f])p===0&&a.push({value:_,label:`G${l} ${f==="max"?"≤":"≥"} ${_} g`,color:du[h],dash:[6,3]})});const c=i.rig.doc.safety?.msdv_max_m_s15;return[{id:"lengths",title:"Cable lengths",unit:"m",x:e.t,ys:e.length,names:n,colors:fu,includeLimits:!1,limits:[...s(t.length_min_m,"length min"),...s(t.length_max_m,"length max")],note:`range ${t.length_min_m??"?"}–${t.length_max_m??"?"} m`},{id:"speeds",title:"Cable speeds",unit:"m/s",x:e.t,ys:e.speed,names:n,colors:fu,includeLimits:!0,limits:typeof t.cable_speed_max_m_s=="number"?[{value:t.cable_speed_max_m_s,label:"speed limit",color:r},{value:-t.cable_speed_max_m_s,label:"speed limit",color:r}]:[]},{id:"tensions",title:"Cable tensions",unit:"N",x:e.t,ys:e.tension,names:n,colors:fu,includeLimits:!0,limits:[...s(t.tension_min_N,"t_min"),...s(t.tension_max_N,"t_max")]},{id:"riderG",title:"Rider G (rider frame)",unit:"g",x:e.t,ys:i.riderG,names:["Gx","Gy","Gz"],colors:du,includeLimits:!0,limits:a},{id:"msdv",title:"Motion-sickness dose (ISO 2631-1, Wf)",unit:"m/s^1.5",x:i.msdvT,ys:i.msdv,names:["MSDV x","MSDV y","MSDV z"],colors:du,includeLimits:!1,limits:s(c,`limit ${c}`),note:typeof c=="number"?`limit ${c} per axis`:""}]}function sA({api:i,onAuthError:e}){const[t,n]=vt(null),[r,s]=vt([]),[o,a]=vt([]),[c,l]=vt(""),[h,d]=vt(""),[f,p]=vt(null),_=async()=>{l(""),d("");try{const[m,T]=await Promise.all([i.listRides(),i.listRigs()]);n(m),s(T.data)}catch(m){m instanceof Ri&&m.status===401&&e(),l(m.message)}};un(()=>{_(),fetch("/samples.json").then(m=>m.ok?m.json():[]).then(a).catch(()=>a([]))},[i]);const b=async m=>{try{const T=await i.createRide(m);Fl(`#/ride/${T.data.id}`)}catch(T){const O=T;l(`Could not create the ride: ${O.detail??O.message}${O.errors?.length?` (${O.errors.map(D=>`${D.loc}: ${D.msg}`).join("; ")})`:""}`)}},g=async m=>{const T=await i.getRide(m.id);return Number(T.data.revision)!==m.revision?(d(`“${m.name}” was changed elsewhere (now revision ${T.data.revision}, the list shows ${m.revision}).`),null):{doc:T.data,etag:T.etag??""}},v=(m,T)=>{m instanceof Ri&&(m.status===412||m.status===428)?d(`${T}: ${m.detail}`):l(`${T}: ${m.message}`)},S=async m=>{try{const T=await i.getRide(m.id),O=Hl(T.data);O.name=`${O.name} (copy)`.slice(0,200),await i.createRide(O),Zr(`Duplicated “${m.name}”`),await _()}catch(T){v(T,"Duplicate failed")}},M=async(m,T)=>{try{const O=await g(m);if(!O)return;const D=Hl(O.doc);D.name=T,await i.updateRide(m.id,D,O.etag),p(null),Zr(`Renamed to “${T}”`),await _()}catch(O){v(O,"Rename failed")}},E=async m=>{if(confirm(`Delete the ride “${m.name}”? Its revisions and compiled tracks stay in the service's store, but the ride leaves the library.`))try{const T=await g(m);if(!T)return;await i.deleteRide(m.id,T.etag),Zr(`Deleted “${m.name}”`),await _()}catch(T){v(T,"Delete failed")}},C=async()=>{const m=await ch(".yaml,.yml,.json");if(m)try{await b(Wl(m.text))}catch(T){l(`${m.name}: ${T instanceof ha&&T.line?`line ${T.line}: `:""}${T.message}`)}},A=async()=>{const m=await ch(".yaml,.yml,.json");if(m)try{const T=Wl(m.text),O=await i.createRig(T);Zr(`Added rig “${O.data.name}”`),await _()}catch(T){const O=T;l(`${m.name}: ${O.message}${O.errors?.length?` (${O.errors.map(D=>`${D.loc}: ${D.msg}`).join("; ")})`:""}`)}};return R("div",{class:"library",children:[R("section",{class:"card",children:[R("div",{class:"row",children:[R("h2",{style:{margin:0},children:"Rides"}),R("span",{class:"spacer"}),R("button",{class:"primary",onClick:()=>b({...oi(bv),name:`untitled ${new Date().toISOString().slice(0,16).replace("T"," ")}`}),children:"New ride"}),R("select",{"aria-label":"New from sample",value:"",onChange:m=>{const T=o.find(O=>O.name===m.target.value);T&&b({...oi(T.doc),name:`${T.doc.name}`})},children:[R("option",{value:"",children:"New from sample…"}),o.map(m=>R("option",{value:m.name,title:m.description,children:m.name},m.name))]}),R("button",{onClick:C,children:"Import file…"})]}),c&&R("div",{class:"banner error",role:"alert",children:[c,R("span",{class:"spacer"}),R("button",{class:"small",onClick:()=>l(""),children:"×"})]}),h&&R("div",{class:"banner conflict",role:"alert",children:[h,R("span",{class:"spacer"}),R("button",{class:"small",onClick:_,children:"Reload"})]}),t===null?R("p",{class:"muted",children:"Loading…"}):t.length===0?R("p",{class:"muted",children:"No rides yet: create one, start from a sample, or import a ride file."}):R("table",{class:"list","aria-label":"Rides",children:[R("thead",{children:R("tr",{children:[R("th",{children:"Name"}),R("th",{children:"Rig"}),R("th",{children:"Keyframes"}),R("th",{children:"Revision"}),R("th",{children:"Updated"}),R("th",{})]})}),R("tbody",{children:t.map(m=>R("tr",{"data-ride":m.name,children:[R("td",{children:[f?.id===m.id?R("form",{class:"row",onSubmit:T=>{T.preventDefault(),M(m,f.name.trim())},children:[R("input",{type:"text","aria-label":"New name",value:f.name,autoFocus:!0,onInput:T=>p({id:m.id,name:T.target.value}),onKeyDown:T=>{T.key==="Escape"&&p(null)}}),R("button",{class:"small",type:"submit",children:"OK"})]}):R("a",{href:`#/ride/${m.id}`,children:m.name}),m.description?R("div",{class:"muted",style:{fontSize:"11px"},children:m.description}):null]}),R("td",{children:m.rig}),R("td",{children:m.keyframes?.length??""}),R("td",{children:m.revision}),R("td",{class:"muted",children:new Date(m.updated+(/[zZ+]/.test(m.updated.slice(-6))?"":"Z")).toLocaleString()}),R("td",{class:"row",style:{justifyContent:"flex-end"},children:[R("button",{class:"small",onClick:()=>Fl(`#/ride/${m.id}`),children:"Open"}),R("button",{class:"small",onClick:()=>S(m),children:"Duplicate"}),R("button",{class:"small",onClick:()=>p({id:m.id,name:m.name}),children:"Rename"}),R("button",{class:"small danger",onClick:()=>E(m),children:"Delete"})]})]},m.id))})]})]}),R("section",{class:"card",children:[R("div",{class:"row",children:[R("h2",{style:{margin:0},children:"Rigs"}),R("span",{class:"spacer"}),R("button",{onClick:A,children:"Add rig file…"})]}),R("table",{class:"list","aria-label":"Rigs",children:[R("thead",{children:R("tr",{children:[R("th",{children:"Name"}),R("th",{children:"Cables"}),R("th",{})]})}),R("tbody",{children:r.map(m=>R("tr",{children:[R("td",{children:[R("a",{href:`#/rig/${m.id}`,children:m.name})," ",m.builtin&&R("span",{class:"muted",children:"(built-in)"})]}),R("td",{children:m.cables}),R("td",{children:R("button",{class:"small",onClick:()=>Fl(`#/rig/${m.id}`),children:"3-D & workspace"})})]},m.id))})]})]})]})}function oA({api:i,id:e}){const[t,n]=vt(null),[r,s]=vt(""),[o,a]=vt(null),c=Xr(()=>new Fg(i),[i]);if(Zo(c),un(()=>{i.getRig(e).then(h=>{const d=new rh(h.data);n(d),a([...d.homePose])}).catch(h=>s(h.message))},[e]),un(()=>{o&&c.request(e,o,0)},[o?.join(","),e]),r)return R("div",{class:"banner error",role:"alert",children:["Rig ",e,": ",r]});const l=t?.doc;return R("div",{class:"editor",children:[R("div",{class:"toolbar",children:[R("a",{href:"#/",children:"← Library"}),R("span",{class:"name",children:l?.name??e}),R("span",{class:"muted",children:l?`${t.n} cables · ${l.mass_kg??"?"} kg · tension ${l.limits?.tension_min_N}–${l.limits?.tension_max_N} N · length ${l.limits?.length_min_m}–${l.limits?.length_max_m} m`:""}),R("span",{class:"spacer"}),o&&R("span",{class:"mono",children:["probe pose ",o.map(h=>h.toFixed(3)).join(", ")]}),t&&R("button",{class:"small",onClick:()=>a([...t.homePose]),children:"Home pose"})]}),R("div",{class:"left",children:R("div",{class:"card scroll",children:[R("h3",{children:l?.name}),R("p",{class:"muted",children:String(l?.description??"")}),R("p",{children:["Move the probe pose with the gizmo: the readout shows its cable lengths, the bounded tension distribution and the exact static tension margin. ",R("b",{children:"Workspace…"})," maps the wrench-feasible, interference-free positions at one orientation (a job on the service)."]}),l&&R("pre",{class:"report",children:JSON.stringify({limits:l.limits,home_pose:l.home_pose,safety:l.safety},null,1)})]})}),R("div",{class:"view3d",children:R(O0,{api:i,rig:t,rigRef:e,defaultMargin:5,onScene:()=>{},ghost:{pose:o,editable:!0,statics:c.result,pending:c.pending,label:"Probe pose"},onGhostMove:h=>a(h)})})]})}const aA=[["Space","play / pause the compiled track"],["← / →","step 0.1 s back / forward (Shift: 1 s)"],["Home / End","to the start / end of the track"],["Ctrl+Z","undo"],["Ctrl+Shift+Z, Ctrl+Y","redo"],["Ctrl+S","save (PUT with If-Match)"],["Ctrl+Enter","compile"],["↑ / ↓ (J / K)","select the previous / next keyframe"],["Insert, N","new keyframe after the selected one"],["Delete","delete the selected keyframe"],["Alt+↑ / Alt+↓","move the selected keyframe up / down"],["W / E","gizmo: move / rotate"],["F","frame the rig in the 3-D view"],["?","this list"],["Esc","close a dialog"]];function lA({onClose:i}){return R("div",{class:"dialog-back",onClick:i,children:R("div",{class:"dialog",role:"dialog","aria-label":"Keyboard shortcuts",onClick:e=>e.stopPropagation(),children:[R("h2",{children:"Keyboard shortcuts"}),R("table",{children:R("tbody",{children:aA.map(([e,t])=>R("tr",{children:[R("td",{children:R("kbd",{children:e})}),R("td",{children:t})]},e))})}),R("p",{class:"muted",children:"Keys act on the editor when the focus is not in a text field (Ctrl combinations always do)."}),R("button",{onClick:i,children:"Close"})]})})}function xg(i){const e=/^#\/(ride|rig)\/([^/?#]+)/.exec(i);return e?{page:e[1],id:decodeURIComponent(e[2])}:{page:"library"}}function Fl(i){location.hash!==i&&(location.hash=i)}function cA(){const[i,e]=vt(()=>xg(location.hash));return un(()=>{const t=()=>e(xg(location.hash));return addEventListener("hashchange",t),()=>removeEventListener("hashchange",t)},[]),i}function uA(){const[i,e]=vt(()=>Ic.get()),[t,n]=vt(null),[r,s]=vt(!1),o=cA(),a=Xr(()=>{if(!i)return null;const l=new Ng(i);return l.onBusy=(h,d)=>Zr(`The service is busy: retrying in ${h.toFixed(0)} s (attempt ${d})`),l},[i]);if(un(()=>{a&&a.schema("ride").then(l=>n(l.data)).catch(()=>n(null))},[a]),un(()=>{const l=h=>{const d=h.target,f=d&&(d.tagName==="INPUT"||d.tagName==="TEXTAREA"||d.tagName==="SELECT"||d.isContentEditable);h.key==="?"&&!f?(h.preventDefault(),s(p=>!p)):h.key==="Escape"&&s(!1)};return addEventListener("keydown",l),()=>removeEventListener("keydown",l)},[]),!a)return R(or,{children:[R(hA,{onKey:l=>{Ic.set(l),e(l)}}),R(vg,{})]});const c=()=>{Ic.clear(),e(null)};return R(or,{children:[R("header",{class:"top",children:[R("span",{class:"brand",children:"VSS ride planner"}),R("a",{href:"#/",children:"Library"}),R("span",{class:"spacer"}),R("button",{class:"small",onClick:()=>s(!0),title:"Keyboard shortcuts (?)",children:["Shortcuts ",R("kbd",{children:"?"})]}),R("button",{class:"small",onClick:c,children:"Sign out"})]}),R("main",{children:[o.page==="library"&&R(sA,{api:a,onAuthError:c}),o.page==="ride"&&R(iA,{api:a,id:o.id,schema:t},o.id),o.page==="rig"&&R(oA,{api:a,id:o.id},o.id)]}),r&&R(lA,{onClose:()=>s(!1)}),R(vg,{})]})}function hA({onKey:i}){const[e,t]=vt(""),[n,r]=vt(""),[s,o]=vt(!1);return R("form",{class:"card signin",onSubmit:async c=>{c.preventDefault();const l=e.trim();if(!l){r("Enter the API key `vss serve` printed at its first start (or VSS_BOOTSTRAP_API_KEY).");return}o(!0),r("");try{await new Ng(l).get("/v1/rides?limit=1",{retries:2}),i(l)}catch(h){r(h instanceof Ri&&h.status===401?"This API key is not known to the service.":h.message)}finally{o(!1)}},children:[R("h2",{children:"VSS ride planner"}),R("p",{class:"muted",children:"Sign in with an API key. It is kept for this browser tab only."}),R("label",{for:"api-key",children:"API key"}),R("input",{id:"api-key",type:"password",autoComplete:"off",value:e,onInput:c=>t(c.target.value),placeholder:"vss_…",autoFocus:!0}),n&&R("p",{class:"bad",role:"alert",children:n}),R("p",{children:R("button",{class:"primary",type:"submit",disabled:s,children:"Sign in"})})]})}iv(R(uA,{}),document.getElementById("app"));requestAnimationFrame(()=>{window.__vssFirstPaint=performance.now()});
