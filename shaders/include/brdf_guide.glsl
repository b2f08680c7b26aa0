// The guide's shading functions with the defects its README lists, rewritten for comparison only:
// no roughness floor, an unguarded half vector, attenuation 1 / (c + l d + q d^2) that is infinite
// when c = 0 and the light sits on the surface. The numerics harness runs them beside brdf.glsl to
// count what the guards prevent, and chapter 10 renders with them under --brdf guide to show it.
#ifndef VKT_BRDF_GUIDE_GLSL
#define VKT_BRDF_GUIDE_GLSL

float guideAttenuation(float distance, vec3 coefficients) {
    return 1.0 / (coefficients.x + coefficients.y * distance + coefficients.z * distance * distance);
}

vec3 guideCookTorrance(vec3 N, vec3 V, vec3 L, vec3 baseColour, float metallic, float roughness) {
    const vec3 n = normalize(N), v = normalize(V), l = normalize(L);
    const vec3 h = normalize(v + l);
    const float a = roughness * roughness;
    const float a2 = a * a;
    const float NdotH = max(dot(n, h), 0.0);
    const float denom = NdotH * NdotH * (a2 - 1.0) + 1.0;
    const float D = a2 / (3.14159265359 * denom * denom);
    const float k = (roughness + 1.0) * (roughness + 1.0) / 8.0;
    const float NdotV = max(dot(n, v), 0.0), NdotL = max(dot(n, l), 0.0);
    const float G = (NdotV / (NdotV * (1.0 - k) + k)) * (NdotL / (NdotL * (1.0 - k) + k));
    const vec3 F0 = mix(vec3(0.04), baseColour, metallic);
    const vec3 F = F0 + (1.0 - F0) * pow(clamp(1.0 - max(dot(h, v), 0.0), 0.0, 1.0), 5.0);
    const vec3 specular = D * G * F / (4.0 * NdotV * NdotL + 0.0001);
    const vec3 diffuse = (vec3(1.0) - F) * (1.0 - metallic) * baseColour / 3.14159265359;
    return (diffuse + specular) * NdotL;
}

#endif
